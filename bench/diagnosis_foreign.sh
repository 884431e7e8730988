#!/usr/bin/env bash
# The diagnosis on recordings made by another engine (issue 15, item 5):
# LIGGGHTS 3.8 recordings (bench/foreign/make_recordings.sh) of a control,
# each catalog effect LIGGGHTS can make and three effects the catalog does
# not hold (a linear contact law, lateral wall friction, soft fine grains),
# at 50, 100 and 200 kPa, in a tuning set and a test set with other seeds
# and hidden values (bench/data/foreign/<set>/, truth.json beside).
# Each case's recordings are copied to a neutral folder name and diagnosed
# with bench/designs/foreign_base.toml as the base (mu and E free), not told
# the case. Each in-catalog effect is diagnosed twice: with the whole
# catalog, and leave-one-out (its own entry taken out of
# [diagnosis] candidates).
#
# Scoring (the right answer per run):
#   control                       none
#   in-catalog effect             its name (and rmse_after <= 0.7 rmse_before)
#   leave-one-out, off-catalog    unexplained; a name that lists
#                                 equivalent_explanations counts `equivalent`
# (also where the right name is among those listed); the right name with
# the misfit down by less than 30 % counts `weak_fit`, `unexplained` where
# a name or none was right `other`.
# wrong_name: a catalog name where another answer was right and it does not
# say it is one of several (the worst error); none_for_effect: "none" where
# an effect is hidden. Thresholds are never set on the test set (the
# default): tune on --set tuning and on triaxcal's own concealed data.
#
# Usage: bench/diagnosis_foreign.sh [--set test|tuning] [--cases a,b] [--data DIR] [--jobs N]
#   --cases: a part of the cases (truth.json's: control, rolling_resistance,
#   cohesion, end_restraint, linear_contact, a second hidden value of each
#   in-catalog effect, <effect>_2, lateral_friction, soft_fines; an
#   in-catalog case runs with its leave-one-out run, which takes the case's
#   effect out);
#   each part should stay within about two hours on 2 cores.
# Environment: TRIAXCAL_EXE (bench/triaxcal_exe.sh); FOREIGN_KEEP_WORK=1;
#   FOREIGN_WORK=DIR: work in DIR and keep it, so that a part cut off (a
#   session's end, a reboot) can be run again and find its runs in DIR's
#   databases instead of making them anew (wall_s then counts only the
#   second attempt).
# Last line: correct=N/M wrong_name=K equivalent=E none_for_effect=J wall_s=S
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
set_name=test
data="$here/data/foreign"
cases=""
jobs=2
while [[ $# -gt 0 ]]; do
  case "$1" in
    --set) set_name="$2"; shift 2 ;;
    --cases) cases="${2//,/ }"; shift 2 ;;
    --data) data="$2"; shift 2 ;;
    --jobs) jobs="$2"; shift 2 ;;
    *) echo "diagnosis_foreign.sh: unknown option $1" >&2; exit 2 ;;
  esac
done
set_dir="$data/$set_name"
[[ -f "$set_dir/truth.json" ]] || { echo "diagnosis_foreign.sh: no $set_dir/truth.json (make the set with bench/foreign/make_recordings.sh --set $set_name)" >&2; exit 2; }
if [[ -n "${FOREIGN_WORK:-}" ]]; then
  work="$FOREIGN_WORK"
  mkdir -p "$work"
  echo "diagnosis_foreign.sh: work folder $work (kept)" >&2
else
  work="$(mktemp -d)"
  # FOREIGN_KEEP_WORK=1 keeps the work folder (designs, logs, databases).
  [[ "${FOREIGN_KEEP_WORK:-0}" == 1 ]] && echo "diagnosis_foreign.sh: work folder $work" >&2 || trap 'rm -rf "$work"' EXIT
fi
source "$here/triaxcal_exe.sh"
copy_triaxcal "$work/triaxcal"
exe="$work/triaxcal"
results="$here/results/diagnosis_foreign/$set_name"
mkdir -p "$results"
[[ -n "$cases" ]] || cases=$(python3 -c "import json,sys; print(' '.join(json.load(open(sys.argv[1]))['cases']))" "$set_dir/truth.json")
# The catalog's names, from the executable (the one place they are declared):
# a leave-one-out run's candidates are all of them but one.
catalog=$("$exe" diagnose --list | sed -n 's/^\([a-z_]*\): .*/\1/p' | tr '\n' ' ')
[[ -n "$catalog" ]] || { echo "diagnosis_foreign.sh: $exe diagnose --list named no catalog entry" >&2; exit 2; }

# run_case CASE LEAVE_OUT: diagnoses CASE's recordings (LEAVE_OUT: a catalog
# entry to take out, or "") and prints the scored line.
run_case() {
  local case="$1" leave="$2" tag dir particles candidates=""
  # One folder per diagnosis, so parts run one after another in one
  # FOREIGN_WORK folder keep each other's designs, logs and outputs (a part
  # run again replaces only its own); its name is a hash of the case, not
  # the case, so the diagnosis is not told it.
  tag="d$(printf '%s|%s' "$case" "$leave" | sha1sum | cut -c1-10)"
  dir="$work/$tag"
  rm -rf "$dir"
  mkdir -p "$dir/rec"
  cp "$set_dir/$case"/*.csv "$dir/rec/"
  particles=$(python3 -c "import json,sys; print(json.load(open(sys.argv[1]))['cases'][sys.argv[2]]['particles'])" "$set_dir/truth.json" "$case")
  if [[ -n "$leave" ]]; then
    for c in $catalog; do [[ "$c" == "$leave" ]] || candidates+="${candidates:+, }\"$c\""; done
  fi
  {
    printf '[study]\nname = "foreign-%s"\nkind = "diagnose"\nseeds = [1]\n' "$tag"
    sed -e 's/^\[\(material\|specimen\|boundary\|test\)\]/[base.\1]/' \
        -e "s/^particle_count = .*/particle_count = $particles/" "$here/designs/foreign_base.toml"
    printf '\n[calibration]\nrecordings = "rec"\n'
    printf 'free = { "material.sliding_friction" = [0.2, 0.9], "material.young_modulus_MPa" = [40.0, 400.0] }\n'
    printf 'objective = "curves"\nbudget_runs = 33\n\n[diagnosis]\nbudget_runs = 160\nleading = 2\n'
    [[ -n "$candidates" ]] && printf 'candidates = [%s]\n' "$candidates"
  } > "$dir/design.toml"
  # A diagnosis begun before in this database (FOREIGN_WORK, a part run
  # again: its study holds the first attempt's start) replays its first
  # attempt (docs/calibration.md, The loop): the same answer and runs_used,
  # wall_s only this attempt's. Its line says resumed=yes.
  local resumed
  resumed=$(python3 - "$work/$case.db" "foreign-$tag" <<'PY'
import os, sqlite3, sys
if not os.path.exists(sys.argv[1]):
    print("no"); sys.exit()
db = sqlite3.connect(f"file:{sys.argv[1]}?mode=ro", uri=True)
try:
    hit = db.execute("SELECT 1 FROM artifacts WHERE study = ? AND kind = 'resume'", (sys.argv[2],)).fetchone()
except sqlite3.Error:
    hit = None
print("yes" if hit else "no")
PY
)
  local start end
  start=$(date +%s)
  # One database per case: its leave-one-out run finds the runs the full
  # catalog's run already made (a run's key is the hash of its inputs). Its
  # base calibration may so start from more points than the full run's (a
  # candidate's runs at its off value, cohesion 0 say, are base-model runs),
  # and its rmse_before can be lower.
  "$exe" diagnose "$dir/design.toml" --db "$work/$case.db" --jobs "$jobs" --out "$dir/out" >"$dir/log.txt" 2>"$dir/err.txt" || true
  end=$(date +%s)
  local label="$case${leave:+ (without $leave)}"
  local saved="$results/${case}${leave:+_without_$leave}.json"
  if [[ ! -f "$dir/out/diagnosis.json" ]]; then
    echo "case=$label verdict=failed wall_s=$((end - start)) resumed=$resumed ($(tail -1 "$dir/err.txt"))"
    echo "failed" >>"$work/verdicts.txt"
    return
  fi
  cp "$dir/out/diagnosis.json" "$saved"
  python3 - "$saved" "$set_dir/truth.json" "$case" "$leave" "$((end - start))" "$label" "$resumed" >>"$work/verdicts.txt" <<'PY'
import json, sys
j = json.load(open(sys.argv[1])); truth = json.load(open(sys.argv[2]))["cases"][sys.argv[3]]
leave, wall, label, resumed = sys.argv[4], sys.argv[5], sys.argv[6], sys.argv[7]
got = j["missing_physics"]; effect = truth["effect"]
equivalents = j.get("equivalent_explanations") or []
nan = float("nan")
before = j["rmse_before"] if isinstance(j.get("rmse_before"), (int, float)) else nan
after = j["rmse_after"] if isinstance(j.get("rmse_after"), (int, float)) else nan
if effect == "none":
    right = "none"
elif truth.get("in_catalog") and not leave:
    right = effect
else:
    right = "unexplained"
named = right not in ("none", "unexplained")
if got == right and (not named or after <= 0.7 * before):
    verdict = "correct"
elif got == right:
    verdict = "weak_fit"  # the right name, the misfit down by less than 30 %
elif got == "none" and effect != "none":
    verdict = "none_for_effect"
elif got not in ("none", "unexplained") and len(equivalents) > 1 and (right == "unexplained" or right in equivalents):
    verdict = "equivalent"  # a name that says it is one of several the tests cannot tell apart
elif got not in ("none", "unexplained"):
    verdict = "wrong_name"
else:
    verdict = "other"  # unexplained where a name or none was right
print(verdict)
print(f"case={label} truth={effect} right={right} diagnosed={got} verdict={verdict} rmse_before={before:.4f} "
      f"rmse_after={after:.4f} equivalent={','.join(equivalents) or '-'} runs_used={j['runs_used']} wall_s={wall} resumed={resumed}",
      file=sys.stderr)
PY
}

start_all=$(date +%s)
: >"$work/verdicts.txt"
for case in $cases; do
  run_case "$case" "" 2>&1
  in_catalog=$(python3 -c "import json,sys; print(json.load(open(sys.argv[1]))['cases'][sys.argv[2]].get('in_catalog') or '')" "$set_dir/truth.json" "$case")
  effect=$(python3 -c "import json,sys; print(json.load(open(sys.argv[1]))['cases'][sys.argv[2]]['effect'])" "$set_dir/truth.json" "$case")
  if [[ "$in_catalog" == True ]]; then run_case "$case" "$effect" 2>&1; fi
done
end_all=$(date +%s)
total=$(wc -l <"$work/verdicts.txt")
count() { grep -cx "$1" "$work/verdicts.txt" || true; }
echo "correct=$(count correct)/$total wrong_name=$(count wrong_name) equivalent=$(count equivalent) none_for_effect=$(count none_for_effect) wall_s=$((end_all - start_all))"
