#!/usr/bin/env bash
# Study throughput: the same design run with --jobs 1 and --jobs 2 into
# fresh databases. Prints runs per hour for each, their ratio, and the share
# of the wall time the database writer spent in SQLite.
# Usage: bench/study_throughput.sh [DESIGN.toml]
# Last line: runs_per_hour_jobs1=A runs_per_hour_jobs2=B speedup=S database_share_percent=D
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
root="$(dirname "$here")"
design="${1:-$here/designs/study_bench.toml}"
bash "$root/scripts/build.sh" >/dev/null
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
declare -A rate share
for jobs in 1 2; do
  start=$(date +%s.%N)
  "$root/build/cli/triaxcal" run "$design" --db "$work/jobs$jobs.db" --jobs "$jobs" >"$work/jobs$jobs.log" 2>/dev/null
  end=$(date +%s.%N)
  runs=$("$root/build/cli/triaxcal" query --db "$work/jobs$jobs.db" --format csv \
         "SELECT COUNT(*) FROM runs WHERE status = 'done'" | tail -n 1)
  rate[$jobs]=$(awk -v n="$runs" -v a="$start" -v b="$end" 'BEGIN { printf "%.1f", n / (b - a) * 3600 }')
  share[$jobs]=$(sed -n 's/.*: \([0-9.]*\) % of the wall time in the database/\1/p' "$work/jobs$jobs.log")
  echo "jobs=$jobs runs=$runs wall_s=$(awk -v a="$start" -v b="$end" 'BEGIN { printf "%.1f", b - a }') runs_per_hour=${rate[$jobs]} database_share_percent=${share[$jobs]}"
done
speedup=$(awk -v a="${rate[1]}" -v b="${rate[2]}" 'BEGIN { printf "%.2f", b / a }')
worst_share=$(awk -v a="${share[1]}" -v b="${share[2]}" 'BEGIN { printf "%.2f", (a > b ? a : b) }')
echo "runs_per_hour_jobs1=${rate[1]} runs_per_hour_jobs2=${rate[2]} speedup=$speedup database_share_percent=$worst_share"
