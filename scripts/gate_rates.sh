#!/usr/bin/env bash
# The solver-change gate's measured rates (docs/validation.md#gate-rates): applies each change of
# validation/mutants/harmless/ (last-bit perturbations, summation orders, a thread count) and
# validation/mutants/graded/ (bugs of 1, 3 and 10 %) in turn, rebuilds gsph, runs
# `gsph validate --baseline BASELINE --fail-fast CASES` with it, puts the source back and records
# the verdicts. A harmless change that fails the gate is a false alarm; a graded bug that passes it
# is missed. Rows go to results/gate/rows.tsv (one per change, replaced when measured again), the
# report results/gate.md is rendered from them.
#
#   scripts/gate_rates.sh [--cases "CASE..."] [--baseline FILE] [--resume] [CHANGE...]
#   scripts/gate_rates.sh --report
#
# Defaults: the cases of CI's gate (validation/app/gate_cases.txt; the others include checks that are
# FLAKY in the baseline already, docs/validation.md#baseline), every change.
# --resume skips changes already measured on the same source tree, baseline and case list.
set -euo pipefail
cd "$(dirname "$0")/.."

baseline=results/validation/metrics.jsonl
cases="" resume=0 report_only=0
changes=()
while [ $# -gt 0 ]; do
  case "$1" in
    --cases) [ $# -ge 2 ] || { echo "gate_rates.sh: --cases needs a list" >&2; exit 2; }; cases=$2; shift ;;
    --baseline) [ $# -ge 2 ] || { echo "gate_rates.sh: --baseline needs a file" >&2; exit 2; }; baseline=$2; shift ;;
    --resume) resume=1 ;;
    --report) report_only=1 ;;
    -h|--help) sed -n '2,15p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    -*) echo "gate_rates.sh: unknown option $1 (see --help)" >&2; exit 2 ;;
    *) changes+=("$1") ;;
  esac
  shift
done

rows_file=results/gate/rows.tsv
render() {
  python3 scripts/gate_report.py "$rows_file" > results/gate.md
  echo "gate_rates.sh: wrote results/gate.md" >&2
}
if [ "$report_only" = 1 ]; then
  [ -s "$rows_file" ] || { echo "gate_rates.sh: no rows in $rows_file yet" >&2; exit 2; }
  render
  exit 0
fi
[ -s "$baseline" ] || { echo "gate_rates.sh: no baseline file $baseline (scripts/baseline.sh writes it)" >&2; exit 2; }
[ -n "$cases" ] || cases=$(grep '^[a-z]' validation/app/gate_cases.txt | tr '\n' ' ')
if [ ${#changes[@]} -eq 0 ]; then
  for f in validation/mutants/harmless/*.patch validation/mutants/harmless/*.env validation/mutants/graded/*.patch; do
    [ -e "$f" ] && changes+=("$f")
  done
fi
for m in "${changes[@]}"; do
  [ -f "$m" ] || { echo "gate_rates.sh: no change file $m" >&2; exit 2; }
  head -1 "$m" | grep -q '^# ' || { echo "gate_rates.sh: $m: first line must be '# description'" >&2; exit 2; }
  case "$m" in
    *.patch) git apply --check "$m" 2>/dev/null || { echo "gate_rates.sh: $m does not apply to the working tree" >&2; exit 2; } ;;
    *.env) ;;
    *) echo "gate_rates.sh: $m: a change is a .patch or an .env file" >&2; exit 2 ;;
  esac
done
git diff --quiet HEAD -- src || { echo "gate_rates.sh: src/ has uncommitted changes; commit or stash them first" >&2; exit 2; }

# What a row was measured on: the source tree, the baseline's lines of the cases and the case list.
source_id=$(git ls-tree HEAD src cmake CMakeLists.txt | git hash-object --stdin | cut -c1-10)
# The baseline's lines of these cases (another file with the same lines is the same baseline).
baseline_id=$(python3 -c 'import json,sys
cases = set(sys.argv[2].split())
sys.stdout.write("".join(l for l in open(sys.argv[1]) if l.strip() and json.loads(l)["case"] in cases))' \
  "$baseline" "$cases" | git hash-object --stdin | cut -c1-10)
cases_id=$(printf '%s' "$cases" | git hash-object --stdin | cut -c1-10)

export OMP_WAIT_POLICY=${OMP_WAIT_POLICY:-passive}
bash scripts/deps.sh
bash scripts/build.sh >/dev/null

applied=""
restore() { if [ -n "$applied" ]; then git apply -R "$applied"; applied=""; fi; }
trap restore EXIT
trap 'restore; exit 130' INT TERM

mkdir -p "$(dirname "$rows_file")" build/gate-logs
touch "$rows_file"
record() {  # record ROW: replaces the change's row
  { awk -F'\t' -v name="${1%%$'\t'*}" '$1 != name' "$rows_file"; printf '%s\n' "$1"; } |
    sort -t$'\t' -k1,1 > "$rows_file.new"
  mv "$rows_file.new" "$rows_file"
}
measured() {
  awk -F'\t' -v n="$1" -v s="$source_id" -v b="$baseline_id" -v c="$cases_id" \
    '$1 == n && $8 == s && $9 == b && $10 == c { f = 1 } END { exit !f }' "$rows_file"
}

binary=$(mktemp -d)/gsph
for m in "${changes[@]}"; do
  name=${m#validation/mutants/}
  if [ "$resume" = 1 ] && measured "$name"; then
    echo "gate_rates.sh: $name: measured on this tree already (--resume)" >&2
    continue
  fi
  description=$(head -1 "$m" | sed 's/^# //')
  log=build/gate-logs/${name//\//_}.log
  echo "gate_rates.sh: $name: $description (log: $log)" >&2
  env_vars=()
  case "$m" in
    *.patch) git apply "$m"; applied=$m ;;
    *.env) while IFS= read -r line; do case "$line" in ''|'#'*) ;; *) env_vars+=("$line") ;; esac; done < "$m" ;;
  esac
  start=$(date +%s)
  cmake --build build -j2 --target gsph > "$log" 2>&1 || { echo "gate_rates.sh: $name does not build (see $log)" >&2; exit 1; }
  cp build/src/app/gsph "$binary"
  restore
  status=0
  # shellcheck disable=SC2086
  env "${env_vars[@]}" "$binary" validate --baseline "$baseline" --fail-fast $cases >> "$log" 2>&1 || status=$?
  [ "$status" -le 1 ] || { echo "gate_rates.sh: gsph validate exited $status on $name (see $log)" >&2; exit 1; }
  summary=$(grep -m1 '^REGRESSION: ' "$log" || echo "no summary")
  # The rows that failed the gate: case.metric (verdict).
  loud=$(grep -E '^\| .*\*\*(REGRESSION|FLAKY)\*\* \|$' "$log" | awk -F' \\| ' '{sub(/^\| /, "", $1); sub(/ \(reported\)$/, "", $2); v = $NF; gsub(/[*| ]/, "", v); printf "%s%s.%s (%s)", sep, $1, $2, v; sep = "; "}' | cut -c1-600 || true)
  stopped=$(grep -m1 '^Stopped at ' "$log" | sed 's/^Stopped at //; s/ (--fail-fast).*//' || true)
  set_name=${name%%/*}
  record "$name"$'\t'"$set_name"$'\t'"$description"$'\t'"$status"$'\t'"$summary"$'\t'"${loud:-none}"$'\t'"${stopped:-every member ran}"$'\t'"$source_id"$'\t'"$baseline_id"$'\t'"$cases_id"$'\t'"$(( $(date +%s) - start ))"$'\t'"$cases"
done
cmake --build build -j2 --target gsph > /dev/null
render
