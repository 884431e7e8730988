#!/usr/bin/env bash
# Identity calibration benchmark (issue 6): recordings made by the engine at
# a known truth (bench/designs/calibration_truth.toml: mu 0.6, mu_r 0.15,
# E 220 MPa) with another seed and noise, at 50, 100 and 200 kPa, are
# calibrated back with three free parameters within 60 DEM runs, by the
# surrogate mode and by the direct mode (NLopt BOBYQA on the DEM misfit),
# each into a fresh database.
#
# Tolerance: the truth's own misfit (the truth run at the calibration's seed
# against the recordings: what a perfect answer scores, since packings
# differ between seeds). A mode reaches it at the first verified point that
# fits at least as well as the truth. The parameters' errors against the
# truth are printed beside, with the valley the replicate scatter allows.
# Usage: bench/calibration_identity.sh [--jobs N]
# Last line: surrogate_runs_used=.. surrogate_runs_to_tolerance=.. surrogate_wall_s=.. surrogate_misfit=..
#            direct_runs_used=.. direct_runs_to_tolerance=.. direct_wall_s=.. direct_misfit=.. truth_misfit=.. tolerance=..
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
root="$(dirname "$here")"
jobs=2
[[ "${1:-}" == "--jobs" ]] && jobs="$2"
bash "$root/scripts/build.sh" >/dev/null
exe="$root/build/cli/triaxcal"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
cp "$here/designs/calibration_identity.toml" "$work/design.toml"
"$exe" conceal "$here/designs/calibration_truth.toml" --effect none --pressures 50,100,200 --seed 11 \
  --particles 2000 --out "$work/rec" >/dev/null

# The truth's misfit (runs stored in a scratch database, not counted).
"$exe" calibrate "$work/design.toml" --db "$work/truth.db" --jobs "$jobs" \
  --evaluate material.sliding_friction=0.6,material.rolling_friction=0.15,material.young_modulus_MPa=220 \
  >"$work/truth.json"
truth=$(python3 -c "import json,sys; print(json.load(open(sys.argv[1]))['misfit'])" "$work/truth.json")

declare -A used to_tol wall misfit scatter
for mode in surrogate direct; do
  start=$(date +%s.%N)
  "$exe" calibrate "$work/design.toml" --db "$work/$mode.db" --jobs "$jobs" --mode "$mode" \
    --out "$work/$mode" >"$work/$mode.log" 2>"$work/$mode.err"
  end=$(date +%s.%N)
  wall[$mode]=$(awk -v a="$start" -v b="$end" 'BEGIN { printf "%.1f", b - a }')
  read -r used[$mode] misfit[$mode] scatter[$mode] < <(python3 - "$work/$mode/calibration.json" <<'PY'
import json, sys
j = json.load(open(sys.argv[1]))
print(j["runs_used"], j["misfit"]["overall"], j["misfit"]["replicate_scatter"] or 0.0)
PY
)
  mkdir -p "$here/results" && cp "$work/$mode/calibration.json" "$here/results/calibration_identity_$mode.json"
  echo "mode=$mode runs_used=${used[$mode]} wall_s=${wall[$mode]} verified_misfit=${misfit[$mode]} replicate_scatter=${scatter[$mode]}"
  sed -n 's/^  \(material\.[a-z_A-Z]* = .*\)/    \1/p' "$work/$mode.log"
done
tol=$(awk -v t="$truth" 'BEGIN { printf "%.4f", t }')
for mode in surrogate direct; do
  to_tol[$mode]=$(python3 - "$work/$mode/calibration.json" "$tol" <<'PY'
import json, sys
j = json.load(open(sys.argv[1])); tol = float(sys.argv[2])
runs = 0
for e in j["history"]:
    runs += e["new_runs"]
    if e["origin"] not in ("replicate", "held-out") and e["misfit"] is not None and e["misfit"] <= tol:
        print(runs); break
else:
    print("none")
PY
)
done
echo "truth_misfit=$truth tolerance=$tol (the truth's own misfit at the calibration's seed)"
python3 - "$work/surrogate/calibration.json" <<'PY'
import json, sys
j = json.load(open(sys.argv[1]))
truth = {"material.sliding_friction": 0.6, "material.rolling_friction": 0.15, "material.young_modulus_MPa": 220.0}
for f in j["free"]:
    k = f["key"]
    print(f"  surrogate {k}: {j['parameters'][k]:.4g} (truth {truth[k]:g}); valley {f.get('valley')} identified={f.get('identified')}")
PY
echo "surrogate_runs_used=${used[surrogate]} surrogate_runs_to_tolerance=${to_tol[surrogate]} surrogate_wall_s=${wall[surrogate]} surrogate_misfit=${misfit[surrogate]} direct_runs_used=${used[direct]} direct_runs_to_tolerance=${to_tol[direct]} direct_wall_s=${wall[direct]} direct_misfit=${misfit[direct]} truth_misfit=$truth tolerance=$tol"
