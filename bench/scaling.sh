#!/usr/bin/env bash
# Throughput against specimen size: the workload of bench/throughput.sh
# (dense triaxial shear from rest, dt = 2e-6 s, axial strain rate 1/s,
# lateral servo walls at 100 kPa, rolling none) on packings of 8,000, 32,000
# and 128,000 spheres with the grading of the reference packing, made by
# bench/make_packing.sh when missing. triaxcal with 1 and 2 threads and
# LIGGGHTS 3.8 (bench/peers/shear.liggghts, its own `Loop time`) with 1 and
# 2 MPI ranks, all in one loop: every repetition runs every case once, in
# the same order, so a load that comes and goes on the machine touches all
# cases alike. Reports the median and range over the repetitions.
#
# Usage: bench/scaling.sh [--reps 3] [--counts "8000 32000 128000"]
#          [--threads "1 2"] [--warmup 500] [--steps 2000] [--seed 1]
#          [--no-liggghts] [--baseline BENCH_BINARY]
# --baseline adds a second triaxcal_bench_throughput (another build) to the
# loop, run right before the current one, as "baseline".
# Environment: TRIAXCAL_BENCH (the benchmark binary; default
# build/bench/triaxcal_bench_throughput, built first), SCALING_WORK (scratch
# folder; default bench/packings/scaling_work).
# triaxcal also reports its throughput per CPU second, which with 1 thread
# leaves out the time other jobs hold the core on a shared machine.
# Last line: triaxcal_1t 8000=X 32000=Y 128000=Z ratio_128000_to_8000=R
#   cpu_ratio_128000_to_8000=C (median particle-timesteps per second of
#   wall time with 1 thread, and the ratios of the largest to the smallest
#   size by wall and by CPU time).
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
root="$(dirname "$here")"
reps=3; counts="8000 32000 128000"; threads_list="1 2"; warmup=500; steps=2000; seed=1
liggghts_on=1; baseline=""
while [ $# -gt 0 ]; do
  case "$1" in
    --reps) reps="$2"; shift 2 ;;
    --counts) counts="$2"; shift 2 ;;
    --threads) threads_list="$2"; shift 2 ;;
    --warmup) warmup="$2"; shift 2 ;;
    --steps) steps="$2"; shift 2 ;;
    --seed) seed="$2"; shift 2 ;;
    --no-liggghts) liggghts_on=0; shift ;;
    --baseline) baseline="$2"; shift 2 ;;
    -h|--help) sed -n '2,/^set -euo/p' "$0" | sed '$d; s/^# \{0,1\}//'; exit 0 ;;
    *) echo "scaling.sh: unknown option $1 (see --help)" >&2; exit 2 ;;
  esac
done
work="${SCALING_WORK:-$here/packings/scaling_work}"
mkdir -p "$work"
say() { echo "scaling.sh: $*" >&2; }

# The binaries run from copies, so a rebuild during the loop changes nothing.
if [ -z "${TRIAXCAL_BENCH:-}" ]; then
  (cd "$root" && flock /tmp/triaxcal-build.lock cmake --build build -j"$(nproc)" \
     --target triaxcal triaxcal_bench_throughput >/dev/null)
  TRIAXCAL_BENCH="$root/build/bench/triaxcal_bench_throughput"
fi
cp "$TRIAXCAL_BENCH" "$work/bench_current"
engines="current"
if [ -n "$baseline" ]; then cp "$baseline" "$work/bench_baseline"; engines="baseline current"; fi
if [ "$liggghts_on" = 1 ] && ! command -v liggghts >/dev/null; then
  say "liggghts not installed (Debian package liggghts): LIGGGHTS cases skipped"; liggghts_on=0
fi

packing_of() { echo "$here/packings/packing_${1}_seed${seed}.txt"; }
for n in $counts; do
  f=$(packing_of "$n")
  if [ ! -f "$f" ]; then
    say "making $f"
    bash "$here/make_packing.sh" --count "$n" --seed "$seed" --threads 2 --out "$f" >&2
  fi
  if [ "$liggghts_on" = 1 ]; then
    python3 "$here/peers/peers.py" liggghts-inputs "$f" "$work/liggghts_$n" > /dev/null
  fi
done

results="$work/results.txt"; : > "$results"
echo "# $(date -u +%Y-%m-%dT%H:%MZ) $(git -C "$root" rev-parse --short HEAD 2>/dev/null || echo '?'); warm-up $warmup, timed $steps steps; load before: $(cut -d' ' -f1-3 /proc/loadavg)" >&2
for rep in $(seq 1 "$reps"); do
  for n in $counts; do
    f=$(packing_of "$n")
    for t in $threads_list; do
      for e in $engines; do
        out=$(OMP_NUM_THREADS=$t "$work/bench_$e" --packing "$f" --rolling none --threads "$t" \
                --warmup "$warmup" --steps "$steps")
        v=$(sed -n 's/^particle_steps_per_s=//p' <<< "$out")
        c=$(sed -n 's/^particle_steps_per_cpu_s=//p' <<< "$out")
        echo "triaxcal_$e $n $t $v ${c:-nan}" >> "$results"
        say "rep $rep: triaxcal ($e) n=$n threads=$t: $v (per CPU second: ${c:-?}; $(sed -n 's/.*\(pairs=[0-9]*\).*\(rebuilds=[0-9]*\).*/\1 \2/p' <<< "$out"))"
      done
      if [ "$liggghts_on" = 1 ]; then
        d="$work/liggghts_$n"
        (cd "$d" && OMP_NUM_THREADS=1 mpirun --allow-run-as-root --bind-to none -np "$t" liggghts \
           -in "$here/peers/shear.liggghts" -var NWARM "$warmup" -var NSTEPS "$steps" -var THERMO 1000 -var KI 1000 \
           -log "log_np$t" > "run_np$t.log" 2>&1) || { say "LIGGGHTS failed on $n spheres, $t ranks (see $d/run_np$t.log)"; continue; }
        v=$(python3 "$here/peers/peers.py" throughput "$d/log_np$t" | cut -d' ' -f1)
        echo "liggghts $n $t $v nan" >> "$results"
        say "rep $rep: LIGGGHTS n=$n ranks=$t: $v"
      fi
    done
  done
done
echo "# load after: $(cut -d' ' -f1-3 /proc/loadavg)" >&2

python3 - "$results" "$counts" "$threads_list" <<'EOF'
import math, statistics, sys
rows = [l.split() for l in open(sys.argv[1]) if l.strip()]
counts, threads = sys.argv[2].split(), sys.argv[3].split()
wall, cpu = {}, {}
for engine, n, t, v, c in rows:
    wall.setdefault((engine, n, t), []).append(float(v))
    if not math.isnan(float(c)):
        cpu.setdefault((engine, n, t), []).append(float(c))
engines = sorted({r[0] for r in rows}, key=lambda e: (e != 'triaxcal_baseline', e != 'triaxcal_current', e))
names = {'triaxcal_current': 'triaxcal', 'triaxcal_baseline': 'triaxcal (baseline)', 'liggghts': 'LIGGGHTS 3.8'}
def table(runs, what):
    print('%s, median (min-max) over the repetitions:' % what)
    print()
    print('| engine | cores | ' + ' | '.join('%s spheres' % n for n in counts) + ' | %s / %s |' % (counts[-1], counts[0]))
    print('|---|---|' + '---|' * (len(counts) + 1))
    for e in engines:
        for t in threads:
            cells, med = [], {}
            for n in counts:
                v = runs.get((e, n, t))
                if not v:
                    cells.append('-')
                    continue
                med[n] = statistics.median(v)
                cells.append('%.3g (%.3g-%.3g)' % (med[n], min(v), max(v)))
            if not med:
                continue
            ratio = '%.2f' % (med[counts[-1]] / med[counts[0]]) if counts[-1] in med and counts[0] in med else '-'
            print('| %s | %s | %s | %s |' % (names.get(e, e), t, ' | '.join(cells), ratio))
    print()
table(wall, 'particle-timesteps per second of wall time')
if cpu:
    table({k: v for k, v in cpu.items() if k[2] == '1'}, 'particle-timesteps per CPU second (1 thread)')
def med(runs, n):
    v = runs.get(('triaxcal_current', n, '1'))
    return statistics.median(v) if v else None
line = 'triaxcal_1t ' + ' '.join('%s=%.4g' % (n, med(wall, n)) for n in counts if med(wall, n))
if med(wall, counts[0]) and med(wall, counts[-1]):
    line += ' ratio_%s_to_%s=%.3f' % (counts[-1], counts[0], med(wall, counts[-1]) / med(wall, counts[0]))
if med(cpu, counts[0]) and med(cpu, counts[-1]):
    line += ' cpu_ratio_%s_to_%s=%.3f' % (counts[-1], counts[0], med(cpu, counts[-1]) / med(cpu, counts[0]))
print(line)
EOF
