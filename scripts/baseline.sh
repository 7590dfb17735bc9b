#!/usr/bin/env bash
# Writes the committed baseline of `gsph validate --baseline` (docs/validation.md#baseline): every
# case of the default run as a noise ensemble of member 0 and N perturbed members (starts moved by
# 1e-9 of the spacing), every member's values kept, one JSON line per case, in the default run's
# order. The cases run one per core (one OpenMP thread each; results do not depend on the thread
# count); a case whose perturbation reaches no row stops after two members. GSPH names another
# gsph binary (default build/src/app/gsph).
#   scripts/baseline.sh [-o FILE] [--report DIR] [N]   (defaults: results/validation/metrics.jsonl,
#                                                       no report files, N = 8)
# Exits with 1, after writing FILE, when a check fails in some case (as `gsph validate` does).
set -euo pipefail
cd "$(dirname "$0")/.."
out=results/validation/metrics.jsonl report="" members=8
while [ $# -gt 0 ]; do
  case "$1" in
    -o) [ $# -ge 2 ] || { echo "baseline.sh: -o needs a file" >&2; exit 2; }; out=$2; shift ;;
    --report) [ $# -ge 2 ] || { echo "baseline.sh: --report needs a directory" >&2; exit 2; }; report=$2; shift ;;
    -h|--help) sed -n '2,9p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    *[!0-9]*|'') echo "baseline.sh: N must be a number, got $1" >&2; exit 2 ;;
    *) members=$1 ;;
  esac
  shift
done
[ "$members" -ge 8 ] || { echo "baseline.sh: a comparison needs at least 8 perturbed members, got $members" >&2; exit 2; }
export OMP_WAIT_POLICY=${OMP_WAIT_POLICY:-passive}
# The baseline is the tree's own output: build it first (unless GSPH names a binary).
[ -n "${GSPH:-}" ] || { bash scripts/deps.sh && bash scripts/build.sh >/dev/null; }
gsph=$(realpath "${GSPH:-build/src/app/gsph}")
cores=$(env -u OMP_NUM_THREADS nproc)
parts=$(mktemp -d)
trap 'rm -rf "$parts"' EXIT
cases=$("$gsph" validate --list)
start=$(date +%s)
# One case per process, as many processes as cores; exit 1 (a known failure fails) is expected.
printf '%s\n' $cases | OMP_NUM_THREADS=1 xargs -P "$cores" -I{} sh -c \
  'status=0; "$0" validate --json --ensemble "$1" ${2:+--report "$2"} {} > "$3/{}.jsonl" 2> "$3/{}.err" || status=$?
   [ $status -le 1 ] || { echo "baseline.sh: case {} failed to run:" >&2; cat "$3/{}.err" >&2; exit 255; }
   [ $status -eq 0 ] || touch "$3/a_check_failed"
   tail -1 "$3/{}.err" >&2' "$gsph" "$members" "$report" "$parts"
mkdir -p "$(dirname "$out")"
for c in $cases; do cat "$parts/$c.jsonl"; done > "$out.new"
mv "$out.new" "$out"
echo "baseline.sh: wrote $out ($(wc -l < "$out") cases, $(( $(date +%s) - start )) s)" >&2
# Like `gsph validate`: exit 1 when a check fails in a case.
[ ! -e "$parts/a_check_failed" ] || exit 1
