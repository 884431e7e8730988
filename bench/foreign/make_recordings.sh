#!/usr/bin/env bash
# Foreign recordings: drained triaxial tests of spheres simulated by
# LIGGGHTS 3.8, one folder of concealed recordings per case, for scoring
# triaxcal's diagnosis on data its own engine did not make (README.md here).
#
# Each test: a loose random packing (foreign.py loose) is consolidated
# isotropically to sigma3 by servo walls (consolidate.liggghts, with the
# case's physics on and preparation friction 0.1), exported and sheared at
# 1/s to the final strain (bench/peers/shear.liggghts with the case's model
# file, servo kp 1 ki 1000 as in compare.sh's like-for-like runs); the
# thermo output becomes a recording (foreign.py record): eps_a, q, eps_v,
# resampled to --rows evenly spaced strains, noise 0.5 % of q_peak on q and
# 2e-5 on eps_v from a fixed seed, the case not named anywhere in it.
#
# Usage: bench/foreign/make_recordings.sh [--set tuning|test] [--cases "control cohesion"]
#          [--particles N] [--ratio 10.2] [--pressures "50 100 200"] [--strain 0.15]
#          [--rows 150] [--smoke] [--out DIR] [--work DIR] [--keep]
#   --set        which hidden values and seeds (foreign.py CASES, SET_SEEDS)
#   --cases      cases to make (default all: foreign.py cases; control rolling_resistance
#                cohesion end_restraint linear_contact, the _2 cases,
#                lateral_friction, soft_fines; commas or spaces)
#   --particles  spheres per specimen, every case (default: the count giving
#                a width of --ratio d50, D/d50 = 10.2: 3,391 spheres at H/D = 2,
#                1,696 at H/D = 1)
#   --smoke      300 spheres, 100 kPa only, set `smoke` (the tuning values,
#                its own seeds), written under DIR/smoke/
#   --out        where the sets go (default bench/data/foreign): DIR/SET/CASE/
#                cid_<P>kPa.csv and DIR/SET/truth.json
#   --work       LIGGGHTS runs (default bench/foreign/work, not in git);
#                removed after each test unless --keep
# One LIGGGHTS process at a time, one core. Each test's time is printed and
# appended to WORK/timings.txt. Last line: made=N seconds=T
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
root="$(cd "$here/../.." && pwd)"
set_name=tuning; cases=""; particles=""; ratio=10.2; pressures="50 100 200"
strain=0.15; rows=150; smoke=0; out="$root/bench/data/foreign"; work="$here/work"; keep=0
while [ $# -gt 0 ]; do
  case "$1" in
    --set) set_name="$2"; shift 2 ;;
    --cases) cases="${2//,/ }"; shift 2 ;;
    --particles) particles="$2"; shift 2 ;;
    --ratio) ratio="$2"; shift 2 ;;
    --pressures) pressures="${2//,/ }"; shift 2 ;;
    --strain) strain="$2"; shift 2 ;;
    --rows) rows="$2"; shift 2 ;;
    --smoke) smoke=1; shift ;;
    --out) out="$2"; shift 2 ;;
    --work) work="$2"; shift 2 ;;
    --keep) keep=1; shift ;;
    -h|--help) sed -n '2,/^set -euo/p' "$0" | sed '$d; s/^# \{0,1\}//'; exit 0 ;;
    *) echo "make_recordings.sh: unknown option $1 (see --help)" >&2; exit 2 ;;
  esac
done
fpy() { python3 "$here/foreign.py" "$@"; }
ppy() { python3 "$root/bench/peers/peers.py" "$@"; }
say() { echo "make_recordings.sh: $*" >&2; }
command -v liggghts >/dev/null || { echo "make_recordings.sh: liggghts not found (Debian package liggghts)" >&2; exit 1; }

if [ "$smoke" = 1 ]; then
  set_name=smoke; particles="${particles:-300}"
  [ "$pressures" = "50 100 200" ] && pressures=100
fi
case "$set_name" in tuning|test|smoke) ;; *) echo "make_recordings.sh: --set tuning|test" >&2; exit 2 ;; esac
all_cases=$(fpy cases | tr '\n' ' ')
cases="${cases:-$all_cases}"
for c in $cases; do
  case " $all_cases " in *" $c "*) ;; *) echo "make_recordings.sh: unknown case $c ($all_cases)" >&2; exit 2 ;; esac
done

dt=2e-6; erate=1.0; thermo=250; prep_mu=0.1; vmax=0.1
shear_steps=$(python3 -c "import math; print(math.ceil($strain / ($erate * $dt) - 1e-6) + 1)")
base_seed=$(python3 -c "import sys; sys.path.insert(0, '$here'); import foreign; print(foreign.SET_SEEDS['$set_name'])")
mkdir -p "$work" "$out/$set_name"
particles_json="{"; seeds_json="{"; made=0; t_all=$(date +%s)
ci=0
for c in $all_cases; do
  ci=$((ci + 1))
  case " $cases " in *" $c "*) ;; *) continue ;; esac
  hd=$(fpy hd "$c"); types=$(fpy types "$c")
  n="${particles:-$(fpy count "$c" "$ratio")}"
  dest="$out/$set_name/$c"; mkdir -p "$dest"
  seeds=""
  for p in $pressures; do
    case "$p" in *[!0-9]*|"") echo "make_recordings.sh: pressures are whole kPa ($p)" >&2; exit 2 ;; esac
    seed=$((base_seed + 1000 * ci + p))
    run="$work/$set_name/$c/${p}kPa"; rm -rf "$run"; mkdir -p "$run/consolidate" "$run/shear"
    t0=$(date +%s)
    # Consolidation of a loose packing to sigma3.
    fpy loose "$n" "$hd" "$seed" "$run/consolidate/loose.txt"
    ppy liggghts-inputs "$run/consolidate/loose.txt" "$run/consolidate" "$types" > /dev/null
    fpy model "$c" "$set_name" "$run/consolidate/model.in"
    nprep=$(fpy prep-steps "$run/consolidate/loose.txt" $dt $vmax)
    (cd "$run/consolidate" && liggghts -in "$here/consolidate.liggghts" -var SIG3 "${p}e3" -var MU $prep_mu \
       -var NSTEPS "$nprep" -var DT $dt -var VMAX $vmax -log log.liggghts > run.log 2>&1) ||
      { tail -20 "$run/consolidate/run.log" >&2; say "consolidation failed: $run/consolidate"; exit 1; }
    packed=$(fpy packing "$run/consolidate/final.dump" "$run/consolidate/log.liggghts" "$run/shear/packing.txt" "${p}e3")
    t1=$(date +%s)
    # Shear, the case's model with the spheres' friction 0.5 and its platens.
    ppy liggghts-inputs "$run/shear/packing.txt" "$run/shear" "$types" > /dev/null
    fpy model "$c" "$set_name" "$run/shear/model.in"
    (cd "$run/shear" && liggghts -in "$root/bench/peers/shear.liggghts" -var USEMODEL 1 -var MODEL model.in \
       -var PTYPE 3 -var NSTEPS "$shear_steps" -var DT $dt -var THERMO $thermo -var SIG3 "${p}e3" \
       -var ERATE $erate -var KP 1.0 -var KI 1000 -log log.liggghts > run.log 2>&1) ||
      { tail -20 "$run/shear/run.log" >&2; say "shear failed: $run/shear"; exit 1; }
    t2=$(date +%s)
    rec=$(fpy record "$run/shear" "$dest/cid_${p}kPa.csv" "$p" "$strain" "$rows" $((seed + 500)))
    line="$set_name $c ${p} kPa: $n spheres, H/D $hd; consolidation $nprep steps $((t1 - t0)) s, shear $shear_steps steps $((t2 - t1)) s; $packed; $rec"
    echo "$line"; echo "$(date -u +%Y-%m-%dT%H:%MZ) $line" >> "$work/timings.txt"
    [ "$keep" = 1 ] || rm -rf "$run"
    seeds="${seeds:+$seeds, }\"$p\": $seed"
    made=$((made + 1))
  done
  particles_json+="\"$c\": $n, "; seeds_json+="\"$c\": {$seeds}, "
done
particles_json="${particles_json%, }}"; seeds_json="${seeds_json%, }}"
fpy truth "$set_name" "$out/$set_name/truth.json" "$particles_json" "$seeds_json"
echo "made=$made seconds=$(( $(date +%s) - t_all ))"
