#!/usr/bin/env bash
# Installs what is missing, builds, and runs the default test suite.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install_deps.sh
bash scripts/build.sh
ctest --test-dir build -L default --output-on-failure -j"$(nproc)"
