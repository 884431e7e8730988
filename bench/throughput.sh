#!/usr/bin/env bash
# Throughput on the LIGGGHTS benchmark workload (bench/peers/shear.liggghts on
# bench/peers/reference_packing.txt): 8,000 spheres, dense triaxial shear,
# dt = 2e-6 s, 500 warm-up and 10,000 timed steps. Usage: bench/throughput.sh [--rolling none|epsd2] [--threads N]
# Last line: particle_steps_per_s=X
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
root="$(dirname "$here")"
rolling=none; threads=1; steps=10000; warmup=500
while [ $# -gt 0 ]; do
  case "$1" in
    --rolling) rolling="$2"; shift 2 ;;
    --threads) threads="$2"; shift 2 ;;
    --steps) steps="$2"; shift 2 ;;
    *) echo "throughput.sh: unknown option $1 (use --rolling none|epsd2, --threads N, --steps N)" >&2; exit 2 ;;
  esac
done
packing="${TRIAXCAL_PACKING:-$here/peers/reference_packing.txt}"
[ -f "$packing" ] || { echo "throughput.sh: packing not found: $packing (set TRIAXCAL_PACKING)" >&2; exit 2; }
bash "$root/scripts/build.sh" >/dev/null
exec "$root/build/bench/triaxcal_bench_throughput" --packing "$packing" --rolling "$rolling" \
  --threads "$threads" --warmup "$warmup" --steps "$steps"
