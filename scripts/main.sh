#!/usr/bin/env bash
# The main job: installs what is missing, builds, runs the throughput benchmark.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install_deps.sh
bash bench/throughput.sh
