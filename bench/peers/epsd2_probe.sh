#!/usr/bin/env bash
# The rolling stiffness of the installed LIGGGHTS' epsd2 model, measured on
# two spheres (bench/peers/epsd2_probe.liggghts): the source of the torque
# that tests/engine/contact/rolling_stiffness.test.cpp expects of
# material.rolling_stiffness = "liggghts". Installs the Debian package
# liggghts when it is missing (as root).
# Last line: torque_after_100_steps_Nm=T kr_Nm_per_rad=K
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
if ! command -v liggghts >/dev/null; then
  [ "$(id -u)" -eq 0 ] || { echo "epsd2_probe.sh: liggghts is missing; install the Debian package liggghts" >&2; exit 1; }
  DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends liggghts >/dev/null
fi
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
(cd "$work" && liggghts -in "$here/epsd2_probe.liggghts" -log log.liggghts > run.log 2>&1)
dpkg-query -W -f='LIGGGHTS package ${Version}\n' liggghts 2>/dev/null || true
# Thermo rows: step, z torque on sphere 1 [N m], x force on sphere 1 [N].
awk '$1 == "Step" {on = 1; next} on && NF == 3 && $1 ~ /^[0-9]+$/ {print "step " $1 " torque_z " $2 " force_x " $3; last = $2}
     END {if (last == "") exit 1; printf "torque_after_100_steps_Nm=%s kr_Nm_per_rad=%.6g\n", last, -last / (2 * 1.0 * 1e-6 * 100)}' \
  "$work/log.liggghts"
