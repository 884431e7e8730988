#!/usr/bin/env bash
# The diagnosis on concealed data (issue 7): for each catalog effect and for
# none (the control), recordings are made from bench/designs/diagnosis_base.toml
# with that effect switched on at its hidden value (`triaxcal conceal`:
# another seed, 1.25 x the particles, measurement noise) at 50, 200 and
# 400 kPa; `triaxcal diagnose` then runs on them without being told, with
# mu and E free in the base calibration. Prints the confusion matrix (truth
# by row, the diagnosis by column), the RMSE before and after and the DEM
# runs used per case. corner_breakage weakens the rolling resistance a model
# already has, so it is hidden in, and diagnosed from, the base with rolling
# resistance on (epsd2, mu_r 0.3, the rolling_resistance entry's hidden value),
# with mu_r free in its base calibration as in a real one.
# Usage: bench/diagnosis_confusion.sh [--jobs N] [--particles N] [--height MM] [--young-modulus MPA]
#          [--pressures P1,P2,..] [--strain EPS] [--effects E1,E2,...] [--work DIR]
#   --height: specimen height (default the base's 80 mm; 40 mm makes H/D = 1,
#   the short specimen in which end restraint matters); --young-modulus: the
#   base's E (default 100 MPa), its calibration bounds 0.4 to 4 times it
#   (stiff grains, on which rolling resistance adds about as much strength
#   at every pressure); --pressures: the concealed tests' confining
#   pressures in kPa (default conceal's 50,200,400); --strain: the final
#   axial strain of every test (default the base's 0.08); --effects: a subset
#   of none and the catalog's names (`triaxcal diagnose --list`); --work: a
#   folder kept after the run (default a temporary one, removed), so that an
#   interrupted benchmark started again with the same options and folder
#   resumes: conceal makes the same recordings and diagnose replays its
#   database.
# Environment: TRIAXCAL_EXE (bench/triaxcal_exe.sh).
# Last line: correct=K/N control_flagged=yes|no min_rmse_reduction_percent=R runs_total=N wall_s=S
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
jobs=2
particles=""
height=""
modulus=""
effects_arg=""
pressures=""
strain=""
work=""
while [[ $# -gt 0 ]]; do
  case "$1" in
    --jobs) jobs="$2"; shift 2 ;;
    --particles) particles="$2"; shift 2 ;;
    --height) height="$2"; shift 2 ;;
    --young-modulus) modulus="$2"; shift 2 ;;
    --effects) effects_arg="$2"; shift 2 ;;
    --pressures) pressures="$2"; shift 2 ;;
    --strain) strain="$2"; shift 2 ;;
    --work) work="$2"; shift 2 ;;
    *) echo "unknown option $1" >&2; exit 2 ;;
  esac
done
if [[ -n "$work" ]]; then
  mkdir -p "$work"
else
  work="$(mktemp -d)"
  trap 'rm -rf "$work"' EXIT
fi
# A copy of the executable (TRIAXCAL_EXE, else a fresh build), so a rebuild
# during the benchmark does not change it.
source "$here/triaxcal_exe.sh"
copy_triaxcal "$work/triaxcal"
exe="$work/triaxcal"
cp "$here/designs/diagnosis_base.toml" "$work/base.toml"
[[ -n "$particles" ]] && sed -i "s/^particle_count = .*/particle_count = $particles/" "$work/base.toml"
[[ -n "$height" ]] && sed -i "s/^height_mm = .*/height_mm = $height/" "$work/base.toml"
[[ -n "$modulus" ]] && sed -i "s/^young_modulus_MPa = .*/young_modulus_MPa = $modulus/" "$work/base.toml"
[[ -n "$strain" ]] && sed -i "s/^final_axial_strain = .*/final_axial_strain = $strain/" "$work/base.toml"
conceal_pressures=()
[[ -n "$pressures" ]] && conceal_pressures=(--pressures "$pressures")
base_modulus=$(sed -n 's/^young_modulus_MPa = //p' "$work/base.toml")
e_bounds=$(python3 -c "e = float('$base_modulus'); print('[%r, %r]' % (0.4 * e, 4.0 * e))")
# The catalog's names, from the executable (the one place they are declared).
mapfile -t catalog < <("$exe" diagnose --list | sed -n 's/^\([a-z_]*\): .*/\1/p')
[[ ${#catalog[@]} -gt 0 ]] || { echo "diagnosis_confusion.sh: $exe diagnose --list named no catalog entry" >&2; exit 2; }
effects=(none "${catalog[@]}")
# The rolling_resistance entry's hidden value and bounds, from the same
# listing: the base corner breakage is hidden in, and its mu_r bounds.
rolling_line=$("$exe" diagnose --list | grep -m1 'material.rolling_friction')
mu_r_hidden=$(sed -n 's/.*hidden value \([0-9.e+-]*\),.*/\1/p' <<< "$rolling_line")
mu_r_bounds=$(sed -n 's/.*bounds \([0-9.e+-]*\) to \([0-9.e+-]*\),.*/\1 \2/p' <<< "$rolling_line" |
  python3 -c "import sys; lo, hi = map(float, sys.stdin.read().split()); print('[%r, %r]' % (lo, hi))" 2>/dev/null || true)
[[ -n "$mu_r_hidden" && -n "$mu_r_bounds" ]] || { echo "diagnosis_confusion.sh: no rolling_friction in the catalog listing" >&2; exit 2; }
[[ -n "$effects_arg" ]] && IFS=, read -r -a effects <<< "$effects_arg"
suffix=""
[[ -n "$height" ]] && suffix="_h$height"
[[ -n "$modulus" ]] && suffix="${suffix}_E$modulus"
[[ -n "$pressures" ]] && suffix="${suffix}_p${pressures//,/-}"
[[ -n "$strain" ]] && suffix="${suffix}_strain$strain"
[[ -n "$particles" ]] && suffix="${suffix}_n$particles"
results="$here/results/diagnosis"
mkdir -p "$results"
start_all=$(date +%s.%N)
declare -A got before after runs
for e in "${effects[@]}"; do
  cp "$work/base.toml" "$work/base_$e.toml"
  if [[ "$e" == corner_breakage ]]; then
    sed -i -e 's/^rolling_model = .*/rolling_model = "epsd2"/' -e "s/^rolling_friction = .*/rolling_friction = $mu_r_hidden/" "$work/base_$e.toml"
  fi
  "$exe" conceal "$work/base_$e.toml" --effect "$e" --out "$work/rec_$e" --truth "$work/truth_$e.json" \
    "${conceal_pressures[@]}" >/dev/null 2>&1
  sed -e 's/^\[\(material\|specimen\|boundary\|test\)\]/[base.\1]/' "$work/base_$e.toml" > "$work/base_part.toml"
  {
    printf '[study]\nname = "concealed-%s"\nkind = "diagnose"\nseeds = [1]\n' "$e"
    cat "$work/base_part.toml"
    printf '\n[calibration]\nrecordings = "rec_%s"\n' "$e"
    # A third free parameter (mu_r for corner breakage) gets half as many
    # base runs again: 33 for two, 50 for three.
    rolling_free=""; base_budget=33
    [[ "$e" == corner_breakage ]] && { rolling_free=", \"material.rolling_friction\" = $mu_r_bounds"; base_budget=50; }
    printf 'free = { "material.sliding_friction" = [0.2, 0.9], "material.young_modulus_MPa" = %s%s }\n' "$e_bounds" "$rolling_free"
    printf 'objective = "curves"\nbudget_runs = %d\n\n[diagnosis]\nbudget_runs = 160\nleading = 2\n' "$base_budget"
  } > "$work/design_$e.toml"
  "$exe" diagnose "$work/design_$e.toml" --db "$work/$e.db" --jobs "$jobs" --out "$work/out_$e" \
    >"$work/log_$e.txt" 2>"$work/err_$e.txt"
  cp "$work/out_$e/diagnosis.json" "$results/diagnosis_$e$suffix.json"
  read -r got[$e] before[$e] after[$e] runs[$e] < <(python3 - "$work/out_$e/diagnosis.json" <<'PY'
import json, sys
j = json.load(open(sys.argv[1]))
print(j["missing_physics"], j["rmse_before"], j["rmse_after"], j["runs_used"])
PY
)
  echo "truth=$e diagnosed=${got[$e]} rmse_before=${before[$e]} rmse_after=${after[$e]} runs_used=${runs[$e]}"
done
end_all=$(date +%s.%N)
python3 - "$results" "$suffix" "${catalog[*]}" "${effects[@]}" <<'PY'
import json, sys
folder, suffix, effects = sys.argv[1], sys.argv[2], sys.argv[4:]
names = ["none"] + sys.argv[3].split()
got = {e: json.load(open(f"{folder}/diagnosis_{e}{suffix}.json"))["missing_physics"] for e in effects}
w = max(len(n) for n in names) + 2
print("confusion matrix (rows: hidden effect, columns: diagnosis)")
print(" " * w + "".join(n[:12].rjust(14) for n in names))
for e in effects:
    print(e.ljust(w) + "".join(("1" if got[e] == n else ".").rjust(14) for n in names))
PY
correct=0; control_flagged=no; min_red=100; total=0
# min_rmse_reduction_percent: over the hidden effects named correctly
for e in "${effects[@]}"; do
  [[ "${got[$e]}" == "$e" ]] && correct=$((correct + 1))
  [[ "$e" == none && "${got[$e]}" != none ]] && control_flagged=yes
  total=$((total + runs[$e]))
  if [[ "$e" != none && "${got[$e]}" == "$e" ]]; then
    red=$(awk -v b="${before[$e]}" -v a="${after[$e]}" 'BEGIN { printf "%.1f", 100 * (1 - a / b) }')
    min_red=$(awk -v m="$min_red" -v r="$red" 'BEGIN { print (r < m ? r : m) }')
  fi
done
echo "correct=$correct/${#effects[@]} control_flagged=$control_flagged min_rmse_reduction_percent=$min_red runs_total=$total wall_s=$(awk -v a="$start_all" -v b="$end_all" 'BEGIN { printf "%.0f", b - a }')"
