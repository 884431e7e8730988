#!/usr/bin/env bash
# Dense box packings of any size with the grading of the reference packing
# (bench/peers/reference_packing.txt: radii uniform in 0.5-1.0 mm), made by
# the engine itself: `triaxcal simulate` generates the spheres, grows them in
# a fixed cube, consolidates them with servo walls to 100 kPa (E 1e8 Pa,
# nu 0.25, e 0.5, rho 2650, frictionless walls, mu 0.5 in the final
# consolidation) and exports the packing at the start of shear. The file is
# written in the reference packing's frame (axis y, as bench/peers/peers.py
# unrotate gives), with its `# walls xmin xmax ymin ymax zmin zmax` header.
#
# Deterministic: the same count, seed and engine version give the same file,
# whatever --threads (the engine's results do not depend on the thread count).
#
# Usage: bench/make_packing.sh --count N [--seed S] [--threads T] [--out FILE]
# Default FILE: bench/packings/packing_<N>_seed<S>.txt (bench/packings/ is
# not in git; benchmarks call this script when a packing is missing).
# Environment: TRIAXCAL_BIN (the triaxcal executable; default build/cli/triaxcal,
# built first). Last line: packing=FILE spheres=N porosity=P side_mm=L seconds=T
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
root="$(dirname "$here")"
count=""; seed=1; threads=1; out=""
while [ $# -gt 0 ]; do
  case "$1" in
    --count) count="$2"; shift 2 ;;
    --seed) seed="$2"; shift 2 ;;
    --threads) threads="$2"; shift 2 ;;
    --out) out="$2"; shift 2 ;;
    -h|--help) sed -n '2,/^set -euo/p' "$0" | sed '$d; s/^# \{0,1\}//'; exit 0 ;;
    *) echo "make_packing.sh: unknown option $1 (use --count N, --seed S, --threads T, --out FILE)" >&2; exit 2 ;;
  esac
done
[ -n "$count" ] || { echo "make_packing.sh: --count N is required" >&2; exit 2; }
out="${out:-$here/packings/packing_${count}_seed${seed}.txt}"
mkdir -p "$(dirname "$out")"

if [ -n "${TRIAXCAL_BIN:-}" ]; then
  triaxcal="$TRIAXCAL_BIN"
else
  (cd "$root" && flock /tmp/triaxcal-build.lock cmake --build build -j"$(nproc)" --target triaxcal >/dev/null)
  triaxcal="$root/build/cli/triaxcal"
fi

# Growth porosity: the cube is sized so that `count` spheres with diameters
# uniform in 1-2 mm fill it at this porosity, which makes the engine's PSD
# scale factor 1 (up to sampling noise, about 1e-3 at 8,000 spheres).
# Consolidation at 100 kPa then shrinks the cube. The preparation friction
# sets the final porosity; at 8,000 spheres 0.05 gave 0.352, 0.1 gave 0.363
# and 0.2 gave 0.385, so 0.1 matches the reference packing (0.361, a cube of
# 29.08 mm; this script's: 29.11 mm).
growth_porosity=0.40
preparation_friction=0.1
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT

python3 - "$count" "$seed" "$threads" "$growth_porosity" "$preparation_friction" > "$work/spec.toml" <<'EOF'
import math, sys
count, seed, threads = int(sys.argv[1]), int(sys.argv[2]), int(sys.argv[3])
porosity, friction = float(sys.argv[4]), float(sys.argv[5])
# Mean d^3 of diameters uniform in [1, 2] mm: (2^4 - 1^4) / 4 mm^3.
solid = count * math.pi / 6.0 * (2.0 ** 4 - 1.0) / 4.0
side = (solid / (1.0 - porosity)) ** (1.0 / 3.0)
# Mass passing of a number-uniform grading in d on [1, 2] mm:
# (d^4 - 1) / (2^4 - 1). 51 rows keep the piecewise-linear curve within
# 0.1 % of it; the engine draws 1/d^3 within a row, 6 % of a 2 % wide row.
rows = ',\n'.join('  [%.4f, %.9f]' % (d, (d ** 4 - 1.0) / 15.0) for d in (1.0 + k / 50.0 for k in range(51)))
print('''# written by bench/make_packing.sh
[material]
young_modulus_MPa = 100.0
poisson_ratio = 0.25
sliding_friction = 0.5
rolling_model = "none"
restitution = 0.5
density_kg_m3 = 2650.0

[specimen]
shape = "box"
diameter_mm = %.9f
height_mm = %.9f
particle_count = %d
porosity = %.4f
psd = [
%s
]
preparation_friction = %.4f

[boundary]
platen_friction = 0.0
lateral_friction = 0.0

[test]
confining_pressure_kPa = 100.0
final_axial_strain = 0.0001
measurement = "global"
middle_layers = 3

[run]
seed = %d
threads = %d
max_preparation_steps = 2000000
output_rows = 10
''' % (side, side, count, porosity, rows, friction, seed, threads))
EOF

start=$(date +%s.%N)
"$triaxcal" simulate "$work/spec.toml" --out "$work/run" --export-packing "$work/packing.triaxcal.txt" > "$work/run.log" 2>&1 ||
  { cat "$work/run.log" >&2; echo "make_packing.sh: triaxcal simulate failed" >&2; exit 1; }
python3 "$here/peers/peers.py" unrotate "$work/packing.triaxcal.txt" "$work/packing.txt"
seconds=$(python3 -c "import sys; print('%.0f' % (float(sys.argv[2]) - float(sys.argv[1])))" "$start" "$(date +%s.%N)")
version=$("$triaxcal" --version 2>/dev/null | head -1 || echo '?')
summary=$(python3 - "$work/packing.txt" <<'EOF'
import math, sys
walls, radii = None, []
for line in open(sys.argv[1]):
    if line.startswith('# walls'):
        walls = [float(v) for v in line.split()[-6:]]
    elif line.strip() and not line.startswith('#'):
        radii.append(float(line.split()[3]))
volume = (walls[1] - walls[0]) * (walls[3] - walls[2]) * (walls[5] - walls[4])
solid = sum(4.0 / 3.0 * math.pi * r ** 3 for r in radii)
print('spheres=%d porosity=%.4f side_mm=%.2f r_min_mm=%.4f r_max_mm=%.4f'
      % (len(radii), 1.0 - solid / volume, 1e3 * volume ** (1.0 / 3.0), 1e3 * min(radii), 1e3 * max(radii)))
EOF
)
{
  echo "# bench/make_packing.sh --count $count --seed $seed (triaxcal engine $version): $summary"
  cat "$work/packing.txt"
} > "$work/final.txt"
mv "$work/final.txt" "$out"
echo "packing=$out $summary seconds=$seconds"
