#!/usr/bin/env bash
# Identity calibration benchmark (issues 6 and 14): recordings made by the
# engine at a known truth, with another seed, at 50, 100 and 200 kPa, are
# calibrated back with three free parameters (mu, mu_r, E), each
# calibration into a fresh database. Specimens of 2 400 spheres: D/d50 =
# 10.5, above the size warning's 10.
#
# Part 1, truth A (bench/designs/calibration_truth.toml: mu 0.6, mu_r 0.15,
# E 220 MPa), within 60 DEM runs: the surrogate mode against the direct mode
# (NLopt BOBYQA on the DEM misfit).
# Part 2, truths A and B (mu 0.35, mu_r 0.3, E 90 MPa): single fidelity
# (the surrogate mode above) against multi-fidelity (the space-filling
# points on 400-sphere specimens, calibration.low_fidelity_particles; the
# surrogate's candidates and the answer on the design's 2 400). The
# multi-fidelity search has 60 runs on the design's specimens too, plus its
# 48 small ones (--budget 108): what is compared is the particle-timesteps
# spent until the tolerance is reached, not the budget.
#
# Tolerance, per truth: the truth's own misfit (the truth run at the
# calibration's seed against the recordings: what a perfect answer scores,
# since packings differ between seeds). A search reaches it at the first
# point on the design's specimens that fits at least as well as the truth;
# runs_to_tolerance and particle_steps_to_tolerance count what was spent
# until then (particle-timesteps as the cost model estimates them; the
# small specimens' runs included). The parameters' errors against the
# truth are printed beside, with the valley the replicate scatter allows.
#
# Usage: bench/calibration_identity.sh [--jobs N]
# Environment: TRIAXCAL_EXE, a triaxcal executable to use (default: build/
# via scripts/build.sh); it is copied first, so a rebuild during the run
# does not change it.
# Last line: surrogate_runs_used=.. surrogate_runs_to_tolerance=.. surrogate_wall_s=.. surrogate_misfit=..
#            direct_runs_used=.. direct_runs_to_tolerance=.. direct_wall_s=.. direct_misfit=.. truth_misfit=.. tolerance=..
#            single_fidelity_particle_steps_to_tolerance=A,B multi_fidelity_particle_steps_to_tolerance=A,B
#            multi_over_single=A,B (the ratio per truth; "none" where a search did not reach its tolerance)
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
jobs=2
[[ "${1:-}" == "--jobs" ]] && jobs="${2:?--jobs needs a number}"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
source "$here/triaxcal_exe.sh"
copy_triaxcal "$work/triaxcal"
exe="$work/triaxcal"
mkdir -p "$here/results"

declare -A truth_mu=([A]=0.6 [B]=0.35) truth_mur=([A]=0.15 [B]=0.3) truth_e=([A]=220 [B]=90)
declare -A used to_tol steps_to_tol wall misfit scatter truth_misfit

# One calibration of truth $1 in mode $2 (surrogate, direct or multi): fills
# used/to_tol/steps_to_tol/wall/misfit/scatter[$1.$2].
calibrate() {
  local truth="$1" mode="$2" dir="$work/$1" tag="$1.$2"
  local args=(--mode surrogate) design="$dir/design.toml"
  [[ "$mode" == direct ]] && args=(--mode direct)
  if [[ "$mode" == multi ]]; then
    design="$dir/design_multi.toml"
    args+=(--budget 108)
  fi
  local start end
  start=$(date +%s.%N)
  # A calibration with no answer exits non-zero: its figures then read "none".
  "$exe" calibrate "$design" --db "$dir/$mode.db" --jobs "$jobs" "${args[@]}" --out "$dir/$mode" \
    >"$dir/$mode.log" 2>"$dir/$mode.err" || true
  end=$(date +%s.%N)
  wall[$tag]=$(awk -v a="$start" -v b="$end" 'BEGIN { printf "%.1f", b - a }')
  read -r "used[$tag]" "misfit[$tag]" "scatter[$tag]" "to_tol[$tag]" "steps_to_tol[$tag]" < <(python3 - "$dir/$mode/calibration.json" "${truth_misfit[$truth]}" <<'PY'
import json, os, sys
if not os.path.exists(sys.argv[1]):
    print("0 none 0 none none"); sys.exit(0)
j = json.load(open(sys.argv[1])); tol = float(sys.argv[2])
runs, steps, reached = 0, 0.0, None
for e in j["history"]:
    runs += e["new_runs"]; steps += e.get("particle_steps", 0.0)
    if (e["origin"] not in ("replicate", "held-out") and e.get("fidelity", "high") == "high"
            and e["misfit"] is not None and e["misfit"] <= tol):
        reached = (runs, steps); break
print(j["runs_used"], j["misfit"]["overall"], j["misfit"]["replicate_scatter"] or 0.0,
      reached[0] if reached else "none", f"{reached[1]:.4g}" if reached else "none")
PY
)
  [[ -f "$dir/$mode/calibration.json" ]] || { echo "truth=$truth mode=$mode: no answer ($(tail -1 "$dir/$mode.err"))"; return; }
  cp "$dir/$mode/calibration.json" "$here/results/calibration_identity_${truth}_${mode}.json"
  echo "truth=$truth mode=$mode runs_used=${used[$tag]} runs_to_tolerance=${to_tol[$tag]}" \
       "particle_steps_to_tolerance=${steps_to_tol[$tag]} wall_s=${wall[$tag]} verified_misfit=${misfit[$tag]}" \
       "replicate_scatter=${scatter[$tag]}"
  python3 - "$dir/$mode/calibration.json" "${truth_mu[$truth]}" "${truth_mur[$truth]}" "${truth_e[$truth]}" <<'PY'
import json, sys
j = json.load(open(sys.argv[1]))
truth = {"material.sliding_friction": float(sys.argv[2]), "material.rolling_friction": float(sys.argv[3]),
         "material.young_modulus_MPa": float(sys.argv[4])}
for f in j["free"]:
    k = f["key"]
    print(f"    {k}: {j['parameters'][k]:.4g} (truth {truth[k]:g}); valley {f.get('valley')} identified={f.get('identified')}")
PY
}

for truth in A B; do
  dir="$work/$truth"
  mkdir -p "$dir"
  sed -e "s/^young_modulus_MPa = .*/young_modulus_MPa = ${truth_e[$truth]}.0/" \
      -e "s/^sliding_friction = .*/sliding_friction = ${truth_mu[$truth]}/" \
      -e "s/^rolling_friction = .*/rolling_friction = ${truth_mur[$truth]}/" \
      "$here/designs/calibration_truth.toml" >"$dir/truth.toml"
  cp "$here/designs/calibration_identity.toml" "$dir/design.toml"
  sed 's/^\[calibration\]$/[calibration]\nlow_fidelity_particles = 400/' "$dir/design.toml" >"$dir/design_multi.toml"
  grep -q '^low_fidelity_particles = 400$' "$dir/design_multi.toml" ||
    { echo "calibration_identity.sh: no [calibration] line in the design to add low_fidelity_particles to" >&2; exit 2; }
  "$exe" conceal "$dir/truth.toml" --effect none --pressures 50,100,200 --seed 11 \
    --particles 2400 --out "$dir/rec" >/dev/null
  # The truth's misfit (runs stored in a scratch database, not counted).
  "$exe" calibrate "$dir/design.toml" --db "$dir/truth.db" --jobs "$jobs" \
    --evaluate "material.sliding_friction=${truth_mu[$truth]},material.rolling_friction=${truth_mur[$truth]},material.young_modulus_MPa=${truth_e[$truth]}" \
    >"$dir/truth.json"
  truth_misfit[$truth]=$(python3 -c "import json,sys; print('%.4f' % json.load(open(sys.argv[1]))['misfit'])" "$dir/truth.json")
  echo "truth=$truth mu=${truth_mu[$truth]} mu_r=${truth_mur[$truth]} E=${truth_e[$truth]} MPa:" \
       "truth_misfit=${truth_misfit[$truth]} (the tolerance: the truth's own misfit at the calibration's seed)"
  modes="surrogate multi"
  [[ "$truth" == A ]] && modes="surrogate direct multi"
  for mode in $modes; do calibrate "$truth" "$mode"; done
done

ratio() {
  awk -v m="$1" -v s="$2" 'BEGIN { if (m == "none" || s == "none" || s + 0 == 0) print "none"; else printf "%.2f", m / s }'
}
echo "surrogate_runs_used=${used[A.surrogate]} surrogate_runs_to_tolerance=${to_tol[A.surrogate]} surrogate_wall_s=${wall[A.surrogate]} surrogate_misfit=${misfit[A.surrogate]} direct_runs_used=${used[A.direct]} direct_runs_to_tolerance=${to_tol[A.direct]} direct_wall_s=${wall[A.direct]} direct_misfit=${misfit[A.direct]} truth_misfit=${truth_misfit[A]} tolerance=${truth_misfit[A]} single_fidelity_particle_steps_to_tolerance=${steps_to_tol[A.surrogate]},${steps_to_tol[B.surrogate]} multi_fidelity_particle_steps_to_tolerance=${steps_to_tol[A.multi]},${steps_to_tol[B.multi]} multi_over_single=$(ratio "${steps_to_tol[A.multi]}" "${steps_to_tol[A.surrogate]}"),$(ratio "${steps_to_tol[B.multi]}" "${steps_to_tol[B.surrogate]}")"
