#!/usr/bin/env bash
# The main job: installs what is missing, builds, runs the quickstart study
# and writes its report (the path of its index.md is the last line printed).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install_deps.sh
bash scripts/build.sh
mkdir -p out
build/cli/triaxcal run designs/quickstart.toml --db out/quickstart.db --jobs "$(nproc)"
build/cli/triaxcal report quickstart --db out/quickstart.db --out out/quickstart_report
