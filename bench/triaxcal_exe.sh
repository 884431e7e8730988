# Sourced by the benchmarks: copy_triaxcal DEST puts the triaxcal executable
# they run at DEST: $TRIAXCAL_EXE when set, else build/cli/triaxcal after
# scripts/build.sh. A copy, so a rebuild during a benchmark does not change it.
copy_triaxcal() {
  local dest="$1" repo
  repo="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
  if [ -n "${TRIAXCAL_EXE:-}" ]; then
    cp "$TRIAXCAL_EXE" "$dest"
  else
    bash "$repo/scripts/build.sh" >/dev/null
    cp "$repo/build/cli/triaxcal" "$dest"
  fi
}
