#!/usr/bin/env bash
# Mutation testing (docs/validation.md#mutation-testing): applies each mutant of validation/mutants/
# in turn, rebuilds build/ incrementally, runs the CI test selection (test.sh's ctest stage), puts
# the source back and records which tests failed. A bug mutant is killed when a test fails; a
# harmless change (validation/mutants/harmless/) must pass every test.
#
#   scripts/mutation.sh [--fast] [--resume] [-o REPORT] [MUTANT...]
#   scripts/mutation.sh --report | --smoke
#
# MUTANT: a .patch (first line "# description", then a git diff) or an .env file (first line
# "# description", then VAR=value lines set for the tests); default: every file of
# validation/mutants/{bugs,holdout,graded,harmless}. --fast stops each test run at the first failure
# (the report then names only that test). --smoke is CI's check that this script works: the three
# entries of validation/mutants/smoke.txt, each with its own test selection and expected outcome;
# exit 1 if one differs. Otherwise each entry's row replaces its old one in
# results/mutation/rows.tsv as soon as it is measured (a list can be run in parts; --resume skips
# entries already measured on the same source tree: a full row counts for --fast too, a passing
# --fast row for a full run, as every test ran), the
# report results/mutation.md is rendered from all rows (--report: only that), and the exit status
# is 0 however many mutants survive.
set -euo pipefail
cd "$(dirname "$0")/.."

fast=0 smoke=0 resume=0 report_only=0 report=results/mutation.md
mutants=()
while [ $# -gt 0 ]; do
  case "$1" in
    --fast) fast=1 ;;
    --smoke) smoke=1 ;;
    --resume) resume=1 ;;
    --report) report_only=1 ;;
    -o) [ $# -ge 2 ] || { echo "mutation.sh: -o needs a file" >&2; exit 2; }; report=$2; shift ;;
    -h|--help) sed -n '2,20p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    -*) echo "mutation.sh: unknown option $1 (see --help)" >&2; exit 2 ;;
    *) mutants+=("$1") ;;
  esac
  shift
done

all=results/mutation/rows.tsv
render_report() {
  python3 scripts/mutation_report.py "$all" validation/mutants > "$report"
  echo "mutation.sh: wrote $report" >&2
}
if [ "$report_only" = 1 ]; then
  [ -s "$all" ] || { echo "mutation.sh: no rows in $all yet" >&2; exit 2; }
  render_report
  exit 0
fi

# The source tree the rows belong to: src, validation and the build files (not docs or scripts).
source_id=$(git ls-tree HEAD src validation cmake CMakeLists.txt | git hash-object --stdin | cut -c1-10)
git diff --quiet HEAD -- src validation cmake CMakeLists.txt || source_id="$source_id+changes"
mode=full
[ "$fast" = 1 ] && mode=fast

# Test selection per entry: test.sh's (no known_failure, no long), or smoke.txt's own.
default_tests=(-LE "known_failure|long")
# A bug that slows a case down is killed by the timeout: about twice the slowest case's time in the
# parallel run (SettledColumnDirect, 142-175 s).
per_test_timeout=${GSPH_MUTATION_TEST_TIMEOUT:-400}
# The validation cases that take minutes on 2 cores (ordering in --fast only; every case runs).
slow_cases='SettledColumnDirect|FillingAblation|DamBreak|FluidCases\.Hydrostatic$|ViscousShearWave|RestingColumn'

declare -A expect=() selection=() target=()
if [ "$smoke" = 1 ]; then
  [ ${#mutants[@]} -eq 0 ] || { echo "mutation.sh: --smoke takes no mutant list" >&2; exit 2; }
  # smoke.txt: MUTANT EXPECTED(killed|passes) BUILD-TARGET CTEST-REGEX
  while read -r file outcome build_target regex; do
    case "$file" in ''|'#'*) continue ;; esac
    mutants+=("validation/mutants/$file")
    expect[validation/mutants/$file]=$outcome
    target[validation/mutants/$file]=$build_target
    selection[validation/mutants/$file]=$regex
  done < validation/mutants/smoke.txt
elif [ ${#mutants[@]} -eq 0 ]; then
  for set in bugs holdout graded harmless; do
    for f in validation/mutants/$set/*.patch validation/mutants/$set/*.env; do
      [ -e "$f" ] && mutants+=("$f")
    done
  done
fi

for m in "${mutants[@]}"; do
  [ -f "$m" ] || { echo "mutation.sh: no mutant file $m" >&2; exit 2; }
  head -1 "$m" | grep -q '^# ' || { echo "mutation.sh: $m: first line must be '# description'" >&2; exit 2; }
  case "$m" in
    *.patch)
      git apply --check "$m" 2>/dev/null ||
        { echo "mutation.sh: $m does not apply to the working tree" >&2; exit 2; }
      for f in $(git apply --numstat "$m" | cut -f3); do
        git diff --quiet -- "$f" ||
          { echo "mutation.sh: $f has uncommitted changes; commit or stash them first" >&2; exit 2; }
      done ;;
    *.env) ;;
    *) echo "mutation.sh: $m: a mutant is a .patch or an .env file" >&2; exit 2 ;;
  esac
done

export OMP_WAIT_POLICY=${OMP_WAIT_POLICY:-passive}
cores=$(env -u OMP_NUM_THREADS nproc)  # nproc reports OMP_NUM_THREADS when it is set
bash scripts/deps.sh
env -u OMP_NUM_THREADS bash scripts/build.sh >/dev/null
# ctest runs one test per core; one OpenMP thread each keeps the cores from being oversubscribed.
# Other thread counts: the harmless entry threads-3.env.
export OMP_NUM_THREADS=${OMP_NUM_THREADS:-1}

applied=""
restore() {
  if [ -n "$applied" ]; then git apply -R "$applied"; applied=""; fi
}
# The running ctest, in the background so that a signal is handled at once; on INT or TERM its
# tests are stopped with it.
tests_pid=""
kill_tree() {  # kill_tree PID: the process and its descendants
  local child
  for child in $(pgrep -P "$1"); do kill_tree "$child"; done
  kill "$1" 2>/dev/null || true
}
stop_tests() {
  [ -z "$tests_pid" ] || kill_tree "$tests_pid"
  tests_pid=""
}
trap 'restore' EXIT
trap 'stop_tests; restore; exit 130' INT TERM

build() {  # build [TARGET]
  if [ -n "${1:-}" ]; then cmake --build build -j "$cores" --target "$1"
  else cmake --build build -j "$cores"; fi
}

# run_tests FAILED-FILE CTEST-ARGS...: runs ctest with the entry's variables, appends the names of
# failed tests to FAILED-FILE; fails if a test failed. Sets ran_any when a test ran.
ran_any=""
run_tests() {
  local failed_file=$1 log
  shift
  log=$(mktemp)
  rm -f build/Testing/Temporary/LastTestsFailed.log
  (cd build && exec env "${env_vars[@]}" ctest -j "$cores" --timeout "$per_test_timeout" \
     --output-on-failure "$@" >"$log" 2>&1) &
  tests_pid=$!
  wait "$tests_pid" || true
  tests_pid=""
  grep -q "tests passed" "$log" && ran_any=1
  cat "$log" >> "$entry_log"
  rm -f "$log"
  if [ -s build/Testing/Temporary/LastTestsFailed.log ]; then
    cut -d: -f2- build/Testing/Temporary/LastTestsFailed.log | sed 's/  *#.*//' >> "$failed_file"
    return 1
  fi
}

# record ROW: replaces the entry's row in $all (kept sorted by entry).
record() {
  mkdir -p "$(dirname "$all")"
  touch "$all"
  { awk -F'\t' -v name="${1%%$'\t'*}" '$1 != name' "$all"; printf '%s\n' "$1"; } |
    sort -t$'\t' -k1,1 > "$all.new"
  mv "$all.new" "$all"
}
# already_measured NAME: a row of this source tree in a mode that answers this run's question
# (a fast row that passed ran every test, as a full one does).
already_measured() {
  [ -f "$all" ] && awk -F'\t' -v name="$1" -v src="$source_id" -v mode="$mode" \
    '$1 == name && $5 == src && ($6 == "full" || $6 == mode || $3 == "passed") { found = 1 }
     END { exit !found }' "$all"
}

rows=$(mktemp)
failures=0
built_targets=()
for m in "${mutants[@]}"; do
  name=${m#validation/mutants/}
  description=$(head -1 "$m" | sed 's/^# //')
  build_target=${target[$m]:-}
  if [ -n "${selection[$m]:-}" ]; then tests=(-R "${selection[$m]}"); else tests=("${default_tests[@]}"); fi
  env_vars=()
  ran_any=""
  if [ "$resume" = 1 ] && already_measured "$name"; then
    echo "mutation.sh: $name: measured on this source already (--resume)" >&2
    continue
  fi
  start=$(date +%s)
  # The entry's build and test output, for a look at why a test failed (not part of the report).
  entry_log=build/mutation-logs/${name%.*}.log
  mkdir -p "$(dirname "$entry_log")"
  : > "$entry_log"
  echo "mutation.sh: $name: $description (log: $entry_log)" >&2
  outcome=""
  case "$m" in
    *.patch)
      git apply "$m"
      applied=$m ;;
    *.env)
      while IFS= read -r line; do
        case "$line" in ''|'#'*) ;; *) env_vars+=("$line") ;; esac
      done < "$m" ;;
  esac
  built_targets+=("${build_target:-all}")
  if ! build "$build_target" >"$rows.build" 2>&1; then
    outcome="BUILD FAILED"
    tail -20 "$rows.build" >&2
  else
    failed=$(mktemp)
    if [ "$fast" = 1 ] && [ -z "${selection[$m]:-}" ]; then
      # Cheapest first, each phase only if the last passed: the unit tests (about 30 s), the
      # validation cases of seconds, then the minute-scale ones (slow_cases).
      run_tests "$failed" --stop-on-failure -L unit "${tests[@]}" &&
        run_tests "$failed" --stop-on-failure -L validation -LE "known_failure|long" -E "$slow_cases" &&
        run_tests "$failed" --stop-on-failure -L validation -LE "known_failure|long" -R "$slow_cases" ||
        true
    else
      run_tests "$failed" "${tests[@]}" || true
    fi
    if [ -s "$failed" ]; then
      outcome=$(paste -sd ' ' "$failed")
    elif [ -z "$ran_any" ]; then
      outcome="NO TESTS RAN"
    else
      outcome="passed"
    fi
    rm -f "$failed"
  fi
  restore
  seconds=$(( $(date +%s) - start ))
  echo "mutation.sh: $name: $outcome (${seconds} s)" >&2
  row=$(printf '%s\t%s\t%s\t%s\t%s\t%s' "$name" "$description" "$outcome" "$seconds" "$source_id" "$mode")
  [ "$smoke" = 1 ] || record "$row"
  if [ "$smoke" = 1 ]; then
    want=${expect[$m]}
    if { [ "$want" = killed ] && { [ "$outcome" = passed ] || [ "$outcome" = "BUILD FAILED" ] || [ "$outcome" = "NO TESTS RAN" ]; }; } ||
       { [ "$want" = passes ] && [ "$outcome" != passed ]; }; then
      echo "mutation.sh: smoke: $name should be $want, got: $outcome" >&2
      failures=$((failures + 1))
    fi
  fi
done
trap - EXIT
echo "mutation.sh: rebuilding the unmutated source" >&2
if printf '%s\n' "${built_targets[@]}" | grep -qx all; then build "" >/dev/null
else for t in $(printf '%s\n' "${built_targets[@]}" | sort -u); do build "$t" >/dev/null; done; fi

if [ "$smoke" = 1 ]; then
  rm -f "$rows" "$rows".*
  [ "$failures" = 0 ] && echo "mutation.sh: smoke passed (${#mutants[@]} entries as expected)"
  exit $(( failures > 0 ))
fi
rm -f "$rows" "$rows".*
render_report
