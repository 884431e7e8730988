#!/usr/bin/env bash
# Cost-estimate benchmark: the wall time `--dry-run` predicts from the
# protocol and the engine throughput measured on this machine
# (docs/design.md section 7, "Cost of a plan") against the wall time the
# same work takes, on
#   - the 20-run study bench/designs/cost_study.toml (`triaxcal run`), and
#   - the 16-run calibration bench/designs/cost_calibration.toml
#     (`triaxcal calibrate`), its recordings made by `triaxcal conceal`.
# Each into a fresh database, the throughput measured afresh just before
# (a cache folder of its own). error = (estimated - measured) / measured,
# against the wall time and, since the estimate assumes a free core per
# worker, against the CPU time over the workers (the same on a quiet
# machine; the machine's load is printed before and after).
# The study's particle-timesteps are compared too (the runs store theirs),
# which separates the step model's error from the throughput's.
#
#   bash bench/cost_estimate.sh [--jobs N]     # about 4 min on one free core
#   bash bench/cost_estimate.sh --consolidation
#
# --consolidation measures the consolidation steps the cost model calls
# typical (study/cost_model.hpp, kTypicalConsolidationWindows): 24
# specimens (50-400 kPa, E 50-300 MPa, 500 and 1,500 spheres, epsd2)
# simulated to 0.2 % strain; it prints each one's consolidation windows
# (its preparation steps less the growth, over the 100-step window of the
# default servo) and their median, the figure to put in the constant.
#
# Environment: TRIAXCAL_EXE, a triaxcal executable to use (default: build/
# via scripts/build.sh). It is copied first, so a rebuild during the
# benchmark does not change it.
# Last line: study_error_percent=X calibration_error_percent=Y
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
jobs=1
mode=compare
while [ $# -gt 0 ]; do
  case "$1" in
    --jobs) jobs="$2"; shift 2 ;;
    --consolidation) mode=consolidation; shift ;;
    *) echo "usage: $0 [--jobs N] | --consolidation" >&2; exit 2 ;;
  esac
done
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
source "$here/triaxcal_exe.sh"
copy_triaxcal "$work/triaxcal"
exe="$work/triaxcal"
export XDG_CACHE_HOME="$work/cache"
# timed TIME_FILE ERR_FILE CMD...: runs CMD (its stderr to ERR_FILE),
# writing "wall_s user_s sys_s" to TIME_FILE.
timed() {
  local file="$1" err="$2"; shift 2
  local TIMEFORMAT='%R %U %S'
  { time "$@" 2>"$err" ; } 2>"$file"
}
wall_of() { awk '{ print $1 }' "$1"; }
cpu_of() { awk '{ printf "%.2f", $2 + $3 }' "$1"; }
percent() { awk -v e="$1" -v m="$2" 'BEGIN { printf "%.1f", 100 * (e - m) / m }'; }
estimate_field() { sed -n "s/^estimate .*$1=\([^ ]*\).*/\1/p" "$2"; }

if [ "$mode" = consolidation ]; then
  growth=2000
  windows=()
  for p in 50 100 200 400; do
    for e in 50 100 300; do
      for n in 500 1500; do
        d=$(awk -v n="$n" 'BEGIN { printf "%.3f", 15 * (n / 300) ^ (1 / 3) }')
        cat >"$work/spec.toml" <<EOF
[material]
young_modulus_MPa = $e
sliding_friction = 0.5
rolling_friction = 0.2
rolling_model = "epsd2"
[specimen]
diameter_mm = $d
height_mm = $(awk -v d="$d" 'BEGIN { print 2 * d }')
particle_count = $n
porosity = 0.38
psd = [[0.25, 0.0], [0.30, 0.22], [0.35, 0.50], [0.42, 0.82], [0.50, 1.0]]
[boundary]
lateral_rings = 2
[test]
confining_pressure_kPa = $p
axial_strain_rate_per_s = 2.0
final_axial_strain = 0.002
[run]
growth_steps = $growth
output_rows = 10
EOF
        rm -rf "$work/out"
        if ! "$exe" simulate "$work/spec.toml" --out "$work/out" >/dev/null 2>"$work/err"; then
          echo "p=${p}kPa E=${e}MPa n=$n failed: $(tail -n 1 "$work/err")"
          continue
        fi
        w=$(python3 -c "import json,sys; j=json.load(open(sys.argv[1])); print((j['preparation_steps'] - $growth) // 100)" \
              "$work/out/responses.json")
        windows+=("$w")
        echo "p=${p}kPa E=${e}MPa n=$n consolidation_windows=$w"
      done
    done
  done
  printf '%s\n' "${windows[@]}" | sort -n | awk '{ v[NR] = $1 } END {
    m = NR % 2 ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2
    printf "specimens=%d consolidation_windows_median=%g min=%g max=%g\n", NR, m, v[1], v[NR] }'
  exit 0
fi

echo "machine: $(nproc) cores, load $(uptime | sed 's/.*load average: //')"

# The study.
design="$here/designs/cost_study.toml"
"$exe" run "$design" --dry-run --measure-throughput --db "$work/study.db" --jobs "$jobs" >"$work/study_plan.txt"
study_estimate=$(estimate_field wall_s "$work/study_plan.txt")
study_steps=$(estimate_field particle_steps "$work/study_plan.txt")
saved=$(sed -n 's/.*the packing cache saves \([^)]*\)).*/\1/p' "$work/study_plan.txt")
timed "$work/study.time" "$work/study.err" "$exe" run "$design" --db "$work/study.db" --jobs "$jobs" >"$work/study.log"
study_measured=$(wall_of "$work/study.time")
study_cpu=$(cpu_of "$work/study.time")
# Stored particle-timesteps count each run's growth, also where its packing
# came from the cache: less what the cache saved, they are the work done.
stored_steps=$("$exe" query --db "$work/study.db" --format csv "SELECT SUM(particle_steps) FROM runs" | tail -n 1)
study_error=$(percent "$study_estimate" "$study_measured")
# The estimate is for a free core per worker: on a shared machine compare
# the CPU time too (one worker: the wall time of a free core).
study_cpu_error=$(percent "$study_estimate" "$(awk -v c="$study_cpu" -v j="$jobs" 'BEGIN { print c / j }')")
steps_error=$(awk -v e="$study_steps" -v s="$stored_steps" -v c="$saved" 'BEGIN { printf "%.1f", 100 * (e - (s - c)) / (s - c) }')
grep '^  engine throughput' "$work/study_plan.txt"
echo "study: runs=20 jobs=$jobs estimated_wall_s=$study_estimate measured_wall_s=$study_measured" \
     "error_percent=$study_error measured_cpu_s=$study_cpu cpu_error_percent=$study_cpu_error estimated_particle_steps=$study_steps measured_particle_steps=$(awk -v s="$stored_steps" -v c="$saved" 'BEGIN { printf "%.6g", s - c }')" \
     "steps_error_percent=$steps_error"

# The calibration.
cp "$here/designs/cost_calibration.toml" "$work/calibration.toml"
"$exe" conceal "$work/calibration.toml" --effect none --pressures 100,300 --seed 11 --out "$work/rec" >/dev/null
"$exe" calibrate "$work/calibration.toml" --dry-run --measure-throughput --db "$work/calibration.db" --jobs "$jobs" \
  >"$work/calibration_plan.txt"
calibration_estimate=$(estimate_field wall_s "$work/calibration_plan.txt")
budget=$(estimate_field runs "$work/calibration_plan.txt")
timed "$work/calibration.time" "$work/calibration.err" "$exe" calibrate "$work/calibration.toml" \
  --db "$work/calibration.db" --jobs "$jobs" >"$work/calibration.log"
calibration_measured=$(wall_of "$work/calibration.time")
calibration_cpu=$(cpu_of "$work/calibration.time")
runs_used=$(sed -n 's/.*; \([0-9]*\) DEM runs used.*/\1/p' "$work/calibration.log")
calibration_error=$(percent "$calibration_estimate" "$calibration_measured")
calibration_cpu_error=$(percent "$calibration_estimate" "$(awk -v c="$calibration_cpu" -v j="$jobs" 'BEGIN { print c / j }')")
echo "calibration: budget_runs=$budget runs_used=$runs_used jobs=$jobs estimated_wall_s=$calibration_estimate" \
     "measured_wall_s=$calibration_measured error_percent=$calibration_error measured_cpu_s=$calibration_cpu" \
     "cpu_error_percent=$calibration_cpu_error"
[ "$runs_used" = "$budget" ] || echo "note: the calibration stopped before its budget; the plan is its most"
echo "machine after: load $(uptime | sed 's/.*load average: //')"
echo "study_error_percent=$study_error calibration_error_percent=$calibration_error"
