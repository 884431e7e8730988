#!/usr/bin/env bash
# Installs what is missing, builds, and runs the default test suite.
#
#   bash scripts/test.sh               in this checkout (incremental build in build/)
#   bash scripts/test.sh --standalone  in a copy of the committed tree alone
#
# --standalone proves the repository needs nothing beside it: `git archive`
# copies the tree (HEAD plus uncommitted changes to tracked files; untracked
# files are left out, as a clone would not have them) into an empty folder,
# which is built and tested there, and the throughput benchmark runs there
# on a short count of steps. .ci/run calls it.
set -euo pipefail
cd "$(dirname "$0")/.."

case "${1:-}" in
  "") ;;
  --standalone)
    bash scripts/install_deps.sh
    tree=$(git stash create 2>/dev/null || true)
    tree=${tree:-HEAD}
    scratch=$(mktemp -d)
    trap 'rm -rf "$scratch"' EXIT
    mkdir "$scratch/triaxcal"
    git archive "$tree" | tar -x -C "$scratch/triaxcal"
    echo "test.sh: standalone copy of $(git rev-parse --short HEAD)$([ "$tree" = HEAD ] || echo ' with uncommitted changes') in $scratch/triaxcal"
    cd "$scratch/triaxcal"
    bash scripts/test.sh
    bash bench/throughput.sh --steps 200
    exit 0
    ;;
  *) echo "test.sh: unknown option $1 (use --standalone or nothing)" >&2; exit 2 ;;
esac

bash scripts/install_deps.sh
bash scripts/build.sh
ctest --test-dir build -L default --output-on-failure -j"$(nproc)"
