#!/usr/bin/env bash
# Throughput on the LIGGGHTS benchmark workload (bench/peers/shear.liggghts on
# bench/peers/reference_packing.txt): 8,000 spheres, dense triaxial shear,
# dt = 2e-6 s, 500 warm-up and 10,000 timed steps.
#
# Usage: bench/throughput.sh [--rolling none|epsd2] [--threads N] [--steps N]
#                            [--repeat R] [--busy [K]]
#   --repeat R  R runs; the figures are the median, with the range.
#   --busy [K]  K single-threaded busy loops (default 1) of this script's own
#               run on the machine for the whole measurement, and each
#               repetition runs 1 thread then N threads under that same load,
#               so the time ratio compares like with like.
# Environment: TRIAXCAL_PACKING (another packing file).
# Last line: particle_steps_per_s=X (the N-thread median), then, with
# --repeat or --busy: min=A max=B runs=R, and with N > 1:
# one_thread_particle_steps_per_s=Y time_ratio=T (N-thread time / 1-thread
# time, median over the repetitions) speedup_min=S speedup_max=U.
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
root="$(dirname "$here")"
rolling=none; threads=1; steps=10000; warmup=500; repeat=1; busy=0
while [ $# -gt 0 ]; do
  case "$1" in
    --rolling) rolling="$2"; shift 2 ;;
    --threads) threads="$2"; shift 2 ;;
    --steps) steps="$2"; shift 2 ;;
    --repeat) repeat="$2"; shift 2 ;;
    --busy)
      if [ $# -gt 1 ] && [[ "$2" =~ ^[0-9]+$ ]]; then busy="$2"; shift 2; else busy=1; shift; fi ;;
    *) echo "throughput.sh: unknown option $1 (use --rolling none|epsd2, --threads N, --steps N, --repeat R, --busy [K])" >&2
       exit 2 ;;
  esac
done
packing="${TRIAXCAL_PACKING:-$here/peers/reference_packing.txt}"
[ -f "$packing" ] || { echo "throughput.sh: packing not found: $packing (set TRIAXCAL_PACKING)" >&2; exit 2; }
bash "$root/scripts/build.sh" >/dev/null
bench="$root/build/bench/triaxcal_bench_throughput"

if [ "$repeat" = 1 ] && [ "$busy" = 0 ]; then
  exec "$bench" --packing "$packing" --rolling "$rolling" --threads "$threads" --warmup "$warmup" --steps "$steps"
fi

loops=()
stop_loops() { for pid in "${loops[@]}"; do kill "$pid" 2>/dev/null || true; done; }
trap stop_loops EXIT
for _ in $(seq 1 "$busy"); do
  ( while :; do :; done ) &
  loops+=($!)
done
[ "$busy" = 0 ] || echo "throughput.sh: $busy busy loop(s) running (pids ${loops[*]})"

measure() {  # prints the particle-steps per second of one run with $1 threads
  "$bench" --packing "$packing" --rolling "$rolling" --threads "$1" --warmup "$warmup" --steps "$steps" |
    sed -n 's/^particle_steps_per_s=\([^ ]*\).*/\1/p' | tail -n 1
}
many=() one=() o=""
for r in $(seq 1 "$repeat"); do
  if [ "$threads" != 1 ]; then
    o=$(measure 1); one+=("$o")
  fi
  m=$(measure "$threads"); many+=("$m")
  echo "run $r: ${threads} thread(s) $m${o:+, 1 thread $o} particle-steps/s"
done
stop_loops
python3 - "$threads" "${#many[@]}" "${many[@]}" "${one[@]}" <<'PY'
import statistics, sys
threads, n = int(sys.argv[1]), int(sys.argv[2])
many = [float(v) for v in sys.argv[3:3 + n]]
one = [float(v) for v in sys.argv[3 + n:]]
line = f"particle_steps_per_s={statistics.median(many):.4g} min={min(many):.4g} max={max(many):.4g} runs={n}"
if one:
    speedups = [m / o for m, o in zip(many, one)]
    ratios = [o / m for m, o in zip(many, one)]  # N-thread time / 1-thread time for the same steps
    line += (f" one_thread_particle_steps_per_s={statistics.median(one):.4g} time_ratio={statistics.median(ratios):.3f}"
             f" speedup_min={min(speedups):.3f} speedup_max={max(speedups):.3f}")
print(line)
PY
