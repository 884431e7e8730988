#!/usr/bin/env bash
# triaxcal against LIGGGHTS 3.8 on the same drained triaxial test (issue 8).
#
# Both engines shear the same box packing, from rest, to 10 % axial strain at
# sigma3 = 100 kPa and an axial strain rate of 1/s, with the same contact law
# (Hertz, tangential history; rolling friction none or epsd2 with
# mu_r = 0.1), material (E 1e8 Pa, nu 0.25, e 0.5, mu 0.5, rho 2650),
# frictionless walls of the particles' E and nu, Verlet skin 0.2 mm and
# time step. The bottom platen and the x-, y- walls are fixed, the top
# platen moves at 1/s * H0, the two remaining lateral walls are
# servo-controlled to sigma3 on their current area.
#
# Packings: (a) `reference`, bench/peers/reference_packing.txt (8,000 spheres,
# dt = 2e-6 s; the reference input is bench/peers/shear.liggghts with its
# defaults: proportional servo kp 1, ki 0); (b) `triaxcal`, 8,000 spheres that triaxcal grows and
# consolidates to sigma3 and exports (`simulate --export-packing`), run at
# 0.14347 of its Rayleigh step. triaxcal loads along z, LIGGGHTS (as the
# reference input) along y: peers.py rotates the packings between the frames.
#
# Like-for-like settings (the agreement verdict), found by the diagnostics:
#   - LIGGGHTS' servo gets an integral term (kp 1, ki 1000, vel_max 0.2):
#     with the reference input's proportional servo (kp 1, ki 0) the wall force
#     lags by (wall speed / vel_max) and sigma3 drifts up to ~112 kPa while
#     the specimen dilates. triaxcal's servo is PI already.
#   - triaxcal's epsd2 uses material.rolling_stiffness = "liggghts"
#     (kr = kt R*^2, what LIGGGHTS 3.8 computes; the epsd2 probe below
#     measures it); the default of docs/design.md section 3 is "ai2011" (kr = 2.25 kn mu_r^2 R*^2).
# Diagnostics (reference packing) rerun one side with the other setting:
# LIGGGHTS with the reference input's servo, triaxcal with ai2011.
#
# Outputs under bench/peers/work/ (PEERS_WORK): <packing>_<rolling>/ and
# diagnostics/<name>/ each with compare.{png,svg} (q/sigma3 and eps_v
# against eps_a), responses.md (phi_peak, psi_max, E50, ... side by side,
# all from `triaxcal responses` on recording-format CSVs, so one function
# measures both engines) and the runs; summary.md collects them.
#
# Throughput: separate fixed-step runs of the reference packing, rolling none,
# 500 warm-up + 10,000 timed steps (as bench/throughput.sh), 1 core (LIGGGHTS 1 MPI rank, triaxcal 1 thread) and 2 cores
# (2 ranks, 2 threads), engines alternating, best of --reps. The 10 % runs
# (1 core each) print their own throughput too.
#
# Usage: bench/peers/compare.sh [--strain 0.10] [--packings "reference triaxcal"]
#          [--rolling "none epsd2"] [--no-diagnostics] [--no-throughput]
#          [--reps 2] [--cores 1] [--kp 1.0] [--ki 1000]
#          [--rolling-stiffness liggghts|ai2011] [--platen-friction MU_P]
#
# --platen-friction MU_P: both engines shear with friction MU_P between the
# spheres and the two platens (the lateral walls stay frictionless): the
# catalog's end restraint on the H/D = 1 box, compared on one packing.
# LIGGGHTS gives the platens their own atom type (shear.liggghts PTYPE 3,
# a model file with the same material); triaxcal sets
# boundary.platen_friction, which acts in shear only (the packing is loaded
# consolidated, as LIGGGHTS's is).
# Environment: TRIAXCAL_BUILD (a build folder; default: build/ via
# scripts/build.sh), PEERS_WORK (default bench/peers/work).
# Last line: speed_ratio_1core=R1 speed_ratio_2core=R2 agreement=pass|fail
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
root="$(cd "$here/../.." && pwd)"
reference_packing="$here/reference_packing.txt"
work="${PEERS_WORK:-$here/work}"

strain=0.10; packings="reference triaxcal"; rolling_models="none epsd2"
diagnostics=1; do_throughput=1; reps=2; cores=1
kp=1.0; ki=1000; stiffness=liggghts; platen_mu=0
args=("$@")
while [ $# -gt 0 ]; do
  case "$1" in
    --strain) strain="$2"; shift 2 ;;
    --packings) packings="$2"; shift 2 ;;
    --rolling) rolling_models="$2"; shift 2 ;;
    --no-diagnostics) diagnostics=0; shift ;;
    --no-throughput) do_throughput=0; shift ;;
    --reps) reps="$2"; shift 2 ;;
    --cores) cores="$2"; shift 2 ;;
    --kp) kp="$2"; shift 2 ;;
    --ki) ki="$2"; shift 2 ;;
    --rolling-stiffness) stiffness="$2"; shift 2 ;;
    --platen-friction) platen_mu="$2"; shift 2 ;;
    -h|--help) sed -n '2,/^set -euo/p' "$0" | sed '$d; s/^# \{0,1\}//'; exit 0 ;;
    *) echo "compare.sh: unknown option $1 (see --help)" >&2; exit 2 ;;
  esac
done
sigma3_kpa=100; erate=1.0; mu_r=0.1; thermo=100
E=1e8; NU=0.25; RHO=2650
thr_warm=500; thr_steps=${PEERS_THROUGHPUT_STEPS:-10000}
py() { python3 "$here/peers.py" "$@"; }
say() { echo "compare.sh: $*" >&2; }
pyval() { python3 -c "$1"; }

mkdir -p "$work"

# --- tools ------------------------------------------------------------------
need=()
command -v liggghts >/dev/null || need+=(liggghts)
command -v mpirun >/dev/null || need+=(openmpi-bin)
command -v gnuplot >/dev/null || need+=(gnuplot-nox)
command -v python3 >/dev/null || need+=(python3)
if [ ${#need[@]} -gt 0 ]; then
  say "installing ${need[*]}"
  [ "$(id -u)" -eq 0 ] || { echo "compare.sh: run as root to install ${need[*]}" >&2; exit 1; }
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  apt-get install -y -qq --no-install-recommends "${need[@]}"
fi
if [ -n "${TRIAXCAL_BUILD:-}" ]; then
  build="$TRIAXCAL_BUILD"
  [ -f "$build/CMakeCache.txt" ] || cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release >/dev/null
  cmake --build "$build" -j"$(nproc)" --target triaxcal triaxcal_bench_throughput >/dev/null
else
  build="$root/build"
  if ! bash "$root/scripts/build.sh" > "$work/build.log" 2>&1; then
    # A half-edited test elsewhere in the tree must not stop the comparison.
    say "scripts/build.sh failed (see $work/build.log); building triaxcal and the benchmark only"
    cmake --build "$build" -j"$(nproc)" --target triaxcal triaxcal_bench_throughput >> "$work/build.log" 2>&1
  fi
fi
triaxcal="$build/cli/triaxcal"
bench_bin="$build/bench/triaxcal_bench_throughput"
export OMP_NUM_THREADS=1
mpi() { local n=$1; shift; mpirun --allow-run-as-root --bind-to none -np "$n" "$@"; }
mkdir -p "$work/packings"
summary="$work/summary.md"
{
  echo "# triaxcal vs LIGGGHTS 3.8 ($(date -u +%Y-%m-%dT%H:%MZ), $(git -C "$root" rev-parse --short HEAD 2>/dev/null || echo '?'))"
  echo
  cmdline="bench/peers/compare.sh"; [ ${#args[@]} -eq 0 ] || cmdline+=$(printf ' %q' "${args[@]}")
  echo "Command: \`${TRIAXCAL_BUILD:+TRIAXCAL_BUILD=$TRIAXCAL_BUILD }$cmdline\`; strain $strain, LIGGGHTS servo kp $kp ki $ki," \
       "triaxcal epsd2 stiffness $stiffness, platen friction $platen_mu."
  echo
} > "$summary"

# --- epsd2 probe: the rolling stiffness of the installed LIGGGHTS -----------
probe="$work/epsd2_probe"; rm -rf "$probe"; mkdir -p "$probe"
(cd "$probe" && liggghts -in "$here/epsd2_probe.liggghts" -log log.liggghts > run.log 2>&1)
probe_line=$(python3 - "$probe/log.liggghts" <<'EOF'
import math, sys
rows = [l.split() for l in open(sys.argv[1])]
i = next(k for k, r in enumerate(rows) if r[:1] == ['Step'])
last = next(r for r in reversed(rows[i + 1:]) if len(r) == 3 and r[0] == '100')
torque = float(last[1])
R, d, E, nu, mur, w, dt, n = 0.5e-3, 1e-5, 1e8, 0.25, 0.1, 1.0, 1e-6, 100
es = 1 / (2 * (1 - nu * nu) / E); gs = 1 / (2 * 2 * (2 - nu) * (1 + nu) / E)
kn = 4 / 3 * es * math.sqrt(R * d); kt = 8 * gs * math.sqrt(R * d)
kr = -torque / (2 * w * dt * n)
print('epsd2 probe (2 spheres, R* 0.5 mm, overlap 10 um): LIGGGHTS kr = %.5g N m/rad; '
      'kt R*^2 = %.5g; 2.25 kn mu_r^2 R*^2 = %.5g (ratio %.1f)'
      % (kr, kt * R * R, 2.25 * kn * mur * mur * R * R, kr / (2.25 * kn * mur * mur * R * R)))
EOF
)
echo "$probe_line"
{ echo "$probe_line"; echo; } >> "$summary"

# --- packings ---------------------------------------------------------------
# Each packing in both frames: <name>.triaxcal.txt (axis z), <name>.liggghts.txt (axis y).
spec() {  # spec FILE ROLLING_MODEL FRACTION FINAL_STRAIN OUTPUT_ROWS STIFFNESS
  local mur=0.0; [ "$2" = none ] || mur=$mu_r
  cat > "$1" <<EOF
# written by bench/peers/compare.sh
[material]
young_modulus_MPa = 100.0
poisson_ratio = 0.25
sliding_friction = 0.5
rolling_friction = $mur
rolling_model = "$2"
rolling_stiffness = "$6"
restitution = 0.5
density_kg_m3 = 2650.0
[specimen]
shape = "box"
diameter_mm = 29.0
height_mm = 29.0
particle_count = 8000
porosity = 0.40
psd = [[1.0, 0.0], [2.0, 1.0]]
preparation_friction = 0.0
[boundary]
platen_friction = $platen_mu
lateral_friction = 0.0
wall_stiffness_ratio = 1.0
wall_poisson_ratio = 0.25
[test]
confining_pressure_kPa = $sigma3_kpa
axial_strain_rate_per_s = $erate
final_axial_strain = $4
measurement = "global"
[run]
seed = 7
timestep_fraction = $3
neighbor_skin_fraction = 0.4
output_rows = $5
EOF
}
need_reference=0
case " $packings " in *" reference "*) need_reference=1 ;; esac
[ "$do_throughput" = 1 ] && need_reference=1
if [ "$need_reference" = 1 ]; then
  cp "$reference_packing" "$work/packings/reference.liggghts.txt"
  py rotate "$work/packings/reference.liggghts.txt" "$work/packings/reference.triaxcal.txt"
fi
case " $packings " in *" triaxcal "*)
  # Grown without friction in a 29 mm box, consolidated to sigma3 (dense).
  # Generated once; delete packings/triaxcal.triaxcal.txt to generate again.
  if [ ! -f "$work/packings/triaxcal.triaxcal.txt" ]; then
    say "generating the triaxcal packing (growth and consolidation, a few minutes)"
    spec "$work/packings/generate.toml" none 0.14347 0.0001 10 ai2011
    "$triaxcal" simulate "$work/packings/generate.toml" --out "$work/packings/generate" --threads "$cores" \
      --export-packing "$work/packings/triaxcal.tmp" > "$work/packings/generate.log" 2>&1
    mv "$work/packings/triaxcal.tmp" "$work/packings/triaxcal.triaxcal.txt"
  fi
  py unrotate "$work/packings/triaxcal.triaxcal.txt" "$work/packings/triaxcal.liggghts.txt" ;;
esac
for p in $packings; do
  [ "$p" = reference ] || [ "$p" = triaxcal ] || { echo "compare.sh: unknown packing $p (reference, triaxcal)" >&2; exit 2; }
done

# Time step and step count of a packing: the reference one at the
# reference input's 2e-6 s, the generated one at 0.14347 of its Rayleigh step.
timing() {  # sets dt, frac, steps, rows for packing $1
  if [ "$1" = reference ]; then
    dt=2e-6; frac=$(py fraction "$work/packings/$1.triaxcal.txt" $dt $E $NU $RHO)
  else
    frac=0.14347; dt=$(py timestep "$work/packings/$1.triaxcal.txt" $frac $E $NU $RHO)
  fi
  steps=$(pyval "import math; print(math.ceil($strain / ($erate * $dt) - 1e-6))")
  rows=$(( steps / thermo ))
}

# --- one run of each engine ---------------------------------------------------
# run_triaxcal DIR NAME PACKING ROLLING STIFFNESS -> DIR/NAME.csv, DIR/NAME.json
run_triaxcal() {
  local dir=$1 name=$2 p=$3 r=$4 st=$5
  timing "$p"
  rm -rf "${dir:?}/$name"; mkdir -p "$dir/$name"
  spec "$dir/$name/spec.toml" "$r" "$frac" "$strain" "$rows" "$st"
  "$triaxcal" simulate "$dir/$name/spec.toml" --out "$dir/$name" --threads "$cores" \
    --packing "$work/packings/$p.triaxcal.txt" --no-consolidation > "$dir/$name/run.log" 2>&1
  cp "$dir/$name/curve.csv" "$dir/$name.csv"
  "$triaxcal" responses "$dir/$name.csv" --format json > "$dir/$name.json"
  py sigma3 "$dir/$name.csv" "$dir/$name.json"
  pyval "import json; d = json.load(open('$dir/$name/responses.json')); print('%s: triaxcal %d steps of %.6g s, %d thread(s): %.4g particle-timesteps/s' % ('$name', d['shear_steps'], d['time_step_s'], $cores, d['shear_particle_steps_per_s']))" >> "$dir/runs.txt"
}
# run_liggghts DIR NAME PACKING ROLLING KP KI -> DIR/NAME.csv, DIR/NAME.json
run_liggghts() {
  local dir=$1 name=$2 p=$3 r=$4 k_p=$5 k_i=$6 roll=0
  [ "$r" = none ] || roll=1
  timing "$p"
  rm -rf "${dir:?}/$name"; mkdir -p "$dir/$name"
  local model_args=()
  if [ "$platen_mu" = 0 ]; then
    py liggghts-inputs "$work/packings/$p.liggghts.txt" "$dir/$name" > /dev/null
  else
    # Type 3: the platens, friction platen_mu with the spheres; else the
    # material block of shear.liggghts.
    py liggghts-inputs "$work/packings/$p.liggghts.txt" "$dir/$name" 3 > /dev/null
    local style="hertz tangential history"; [ "$roll" = 0 ] || style+=" rolling_friction epsd2"
    cat > "$dir/$name/model.in" <<EOF
fix pE  all property/global youngsModulus peratomtype $E $E $E
fix pnu all property/global poissonsRatio peratomtype $NU $NU $NU
fix pe  all property/global coefficientRestitution peratomtypepair 3 0.5 0.5 0.5 0.5 0.5 0.5 0.5 0.5 0.5
fix pmu all property/global coefficientFriction peratomtypepair 3 0.5 0.0 $platen_mu 0.0 0.0 0.0 $platen_mu 0.0 0.0
fix pmr all property/global coefficientRollingFriction peratomtypepair 3 $mu_r 0 0 0 0 0 0 0 0
pair_style gran model $style
EOF
    model_args=(-var USEMODEL 1 -var MODEL model.in -var PTYPE 3)
  fi
  (cd "$dir/$name" && mpi "$cores" liggghts -in "$here/shear.liggghts" "${model_args[@]}" -var NSTEPS "$steps" -var ROLL $roll \
     -var MUR $mu_r -var DT "$dt" -var THERMO $thermo -var SIG3 "${sigma3_kpa}e3" -var ERATE $erate \
     -var KP "$k_p" -var KI "$k_i" -log log.liggghts > run.log 2>&1)
  py thermo2csv "$dir/$name/log.liggghts" "$dir/$name.csv" $sigma3_kpa
  "$triaxcal" responses "$dir/$name.csv" --format json > "$dir/$name.json"
  py sigma3 "$dir/$name.csv" "$dir/$name.json"
  read -r lput lprocs lsteps _ < <(py throughput "$dir/$name/log.liggghts")
  echo "$name: LIGGGHTS $lsteps steps of $dt s, $lprocs rank(s): $lput particle-timesteps/s" >> "$dir/runs.txt"
}
# report DIR TITLE LABEL=NAME... : figure, table, section of the summary
report() {
  local dir=$1 title=$2; shift 2
  local tab=() fig=() item
  for item in "$@"; do
    tab+=("${item%%=*}=$dir/${item#*=}.json")
    fig+=("$dir/${item#*=}.csv" "${item%%=*}")
  done
  py table "$dir/responses.md" "${tab[@]}" > /dev/null
  py plot "$dir/compare" "$title" $sigma3_kpa "${fig[@]}"
  { echo "### $title"; echo; sed 's/^/    /' "$dir/runs.txt"; echo; cat "$dir/responses.md"; echo; } >> "$summary"
}

# --- like-for-like agreement runs ---------------------------------------------
agreement=pass
echo "## Agreement (like for like)" >> "$summary"; echo >> "$summary"
for p in $packings; do
  for r in $rolling_models; do
    dir="$work/${p}_$r"; rm -rf "$dir"; mkdir -p "$dir"; : > "$dir/runs.txt"
    timing "$p"
    say "$p packing, rolling $r: $steps steps of $dt s, triaxcal then LIGGGHTS"
    run_triaxcal "$dir" triaxcal "$p" "$r" "$stiffness"
    run_liggghts "$dir" liggghts "$p" "$r" "$kp" "$ki"
    verdict=$(py agree "$dir/triaxcal.json" "$dir/liggghts.json" || true)
    [ "$verdict" = pass ] || agreement=fail
    report "$dir" "$p packing, rolling $r: $verdict" triaxcal=triaxcal "LIGGGHTS 3.8"=liggghts
  done
done

# --- diagnostics --------------------------------------------------------------
case " $packings " in *" reference "*) ;; *) diagnostics=0 ;; esac
if [ "$diagnostics" = 1 ]; then
  echo "## Diagnostics (reference packing)" >> "$summary"; echo >> "$summary"
  for r in $rolling_models; do
    # The reference input's servo: proportional only (kp 1, ki 0).
    dir="$work/diagnostics/servo_$r"; rm -rf "$dir"; mkdir -p "$dir"; : > "$dir/runs.txt"
    cp "$work/reference_$r/triaxcal."{csv,json} "$work/reference_$r/liggghts."{csv,json} "$dir/"
    sed -n "/^triaxcal:/p; /^liggghts:/p" "$work/reference_$r/runs.txt" >> "$dir/runs.txt"
    say "diagnostics: LIGGGHTS with the reference input's servo (kp 1, ki 0), rolling $r"
    run_liggghts "$dir" liggghts_kp_only reference "$r" 1.0 0
    report "$dir" "servo, rolling $r: LIGGGHTS kp 1 ki 0 vs ki $ki" triaxcal=triaxcal \
      "LIGGGHTS ki $ki"=liggghts "LIGGGHTS ki 0"=liggghts_kp_only
  done
  case " $rolling_models " in *" epsd2 "*)
    other=ai2011; [ "$stiffness" = ai2011 ] && other=liggghts
    dir="$work/diagnostics/rolling_stiffness"; rm -rf "$dir"; mkdir -p "$dir"; : > "$dir/runs.txt"
    cp "$work/reference_epsd2/triaxcal."{csv,json} "$work/reference_epsd2/liggghts."{csv,json} "$dir/"
    sed -n "/^triaxcal:/p; /^liggghts:/p" "$work/reference_epsd2/runs.txt" >> "$dir/runs.txt"
    say "diagnostics: triaxcal epsd2 with rolling_stiffness = $other"
    run_triaxcal "$dir" "triaxcal_$other" reference epsd2 "$other"
    report "$dir" "epsd2 rolling stiffness: triaxcal $other vs $stiffness" "triaxcal $stiffness"=triaxcal \
      "triaxcal $other"="triaxcal_$other" "LIGGGHTS 3.8"=liggghts ;;
  esac
fi

# --- throughput -----------------------------------------------------------------
r1=nan; r2=nan
if [ "$do_throughput" = 1 ]; then
  tdir="$work/throughput"; rm -rf "$tdir"; mkdir -p "$tdir"
  py liggghts-inputs "$work/packings/reference.liggghts.txt" "$tdir" > /dev/null
  head="throughput: reference packing, rolling none, $thr_warm warm-up + $thr_steps timed steps, best of $reps"
  echo; echo "$head"
  { echo "## Throughput"; echo; echo "$head (particle-timesteps per second):"; echo; } >> "$summary"
  declare -A best=([l1]=0 [l2]=0 [t1]=0 [t2]=0)
  for rep in $(seq 1 "$reps"); do
    for n in 1 2; do
      (cd "$tdir" && mpi $n liggghts -in "$here/shear.liggghts" -var NWARM $thr_warm -var NSTEPS $thr_steps \
         -var THERMO 1000 -var KP "$kp" -var KI "$ki" -log log_np${n}_r$rep > out_np${n}_r$rep 2>&1)
      l=$(py throughput "$tdir/log_np${n}_r$rep" | cut -d' ' -f1)
      t=$("$bench_bin" --packing "$work/packings/reference.liggghts.txt" --rolling none --threads $n \
            --warmup $thr_warm --steps $thr_steps | tee "$tdir/triaxcal_t${n}_r$rep.txt" |
          sed -n 's/^particle_steps_per_s=//p')
      line="rep $rep, $n core(s): LIGGGHTS $l ($n MPI rank(s)), triaxcal $t ($n thread(s))"
      echo "$line"; echo "    $line" >> "$summary"
      best[l$n]=$(pyval "print(max(${best[l$n]}, $l))")
      best[t$n]=$(pyval "print(max(${best[t$n]}, $t))")
    done
  done
  echo >> "$summary"
  for n in 1 2; do
    line=$(pyval "print('best, %d core(s): LIGGGHTS %.4g, triaxcal %.4g, triaxcal / LIGGGHTS = %.2f' % ($n, ${best[l$n]}, ${best[t$n]}, ${best[t$n]} / ${best[l$n]}))")
    echo "$line"; echo "    $line" >> "$summary"
  done
  r1=$(pyval "print('%.2f' % (${best[t1]} / ${best[l1]}))")
  r2=$(pyval "print('%.2f' % (${best[t2]} / ${best[l2]}))")
  echo >> "$summary"
fi
echo
cat "$summary"
echo "speed_ratio_1core=$r1 speed_ratio_2core=$r2 agreement=$agreement"
