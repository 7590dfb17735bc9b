#!/usr/bin/env bash
# scripts/compare.sh REV [NAME...] [-o DIR]: builds revision REV in a temporary git worktree and the
# working tree, runs the same validation cases (default: all) with both as noise ensembles of 8
# perturbed members (GSPH_ENSEMBLE overrides; docs/validation.md#baseline), and writes
# DIR/comparison.md (every metric of REV against the working tree, a verdict per metric) and overlay
# plots of the dam-break front and hydrostatic pressure of both. DIR defaults to runs/compare/<REV>.
# Exit 1 on a REGRESSION or a FLAKY check.
set -euo pipefail
cd "$(dirname "$0")/.."
usage() { echo "usage: scripts/compare.sh REV [NAME...] [-o DIR]" >&2; exit 2; }
[ $# -ge 1 ] || usage
rev=$1; shift
out=""
names=()
while [ $# -gt 0 ]; do
  case "$1" in
    -o) [ $# -ge 2 ] || usage; out=$2; shift 2 ;;
    -*) usage ;;
    *) names+=("$1"); shift ;;
  esac
done
sha=$(git rev-parse --verify --quiet "$rev^{commit}") || { echo "compare: $rev is not a revision of this repository" >&2; exit 2; }
out=${out:-runs/compare/$rev}
export OMP_WAIT_POLICY=${OMP_WAIT_POLICY:-passive}
bash scripts/deps.sh
bash scripts/build.sh
tree=$(mktemp -d)
trap 'git worktree remove --force "$tree" >/dev/null 2>&1 || rm -rf "$tree"' EXIT
git worktree add --detach --quiet "$tree" "$sha"
echo "compare: building $rev (${sha:0:10}) in a temporary worktree"
cmake -S "$tree" -B "$tree/build" -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$tree/build" --target gsph -j "$(nproc)" >/dev/null
rm -rf "$out/base" "$out/now"
mkdir -p "$out/base" "$out/now"
echo "compare: running the cases with $rev"
base_status=0
ensemble=${GSPH_ENSEMBLE:-8}
"$tree/build/src/app/gsph" validate --json --ensemble "$ensemble" --report "$out/base" "${names[@]}" \
  > "$out/base.jsonl" || base_status=$?
echo "compare: running the cases with the working tree"
status=0
build/src/app/gsph validate --baseline "$out/base.jsonl" --ensemble "$ensemble" --report "$out/now" "${names[@]}" \
  > "$out/table.md" || status=$?
[ "$status" -le 1 ] || { cat "$out/table.md"; exit "$status"; }
/usr/bin/python3 scripts/plots/compare_plots.py "$out/base" "$out/now" --labels "$rev" "working tree" --out-dir "$out"
dirty=""
[ -z "$(git status --porcelain --untracked-files=no)" ] || dirty=" with uncommitted changes"
{
  echo "# $rev (${sha:0:10}) against the working tree ($(git rev-parse --short HEAD)$dirty)"
  echo
  echo "Cases: ${names[*]:-all}. The validation of $rev exited with $base_status."
  echo "A verdict compares the working tree with $rev (docs/validation.md#baseline)."
  echo
  cat "$out/table.md"
  echo
  for png in dam_break_front dam_break_height hydrostatic_pressure; do
    [ -f "$out/$png.png" ] && echo "![$png]($png.png)"
  done
} > "$out/comparison.md"
echo "compare: wrote $out/comparison.md (exit $status)"
exit "$status"
