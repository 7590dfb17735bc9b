#!/usr/bin/env bash
# Build + every test: installs dependencies, builds (Release, asserts on), runs ctest, then the
# mutation-testing smoke (scripts/mutation.sh --smoke), then the AddressSanitizer + UBSan build of
# the unit tests and fuzz-corpus replays (scripts/sanitize.sh).
# GSPH_SKIP_SANITIZE=1 leaves the sanitizer pass out (it adds a second build).
set -euo pipefail
cd "$(dirname "$0")/.."
# Waiting OpenMP threads sleep instead of spinning: spinning barriers cost about 3x on a shared or
# oversubscribed machine (measured, results/performance.md); set OMP_WAIT_POLICY to override.
export OMP_WAIT_POLICY=${OMP_WAIT_POLICY:-passive}
bash scripts/deps.sh
bash scripts/build.sh
(
  cd build
  # Left out: label known_failure (open defects, see README "Status"; `ctest -L known_failure`) and
  # label long (passing cases that take longer than CI allows; `ctest -L long`).
  ctest --output-on-failure -j "$(nproc)" -LE "known_failure|long" "$@"
)
# Mutation-testing smoke: three entries of validation/mutants/smoke.txt, each with its expected
# outcome (docs/validation.md#mutation-testing); it needs the git work tree to restore the source.
if git rev-parse --is-inside-work-tree >/dev/null 2>&1; then
  echo "test.sh: mutation-testing smoke (scripts/mutation.sh --smoke)"
  bash scripts/mutation.sh --smoke
else
  echo "test.sh: not a git work tree: mutation-testing smoke left out"
fi
if [ "${GSPH_SKIP_SANITIZE:-0}" != 1 ]; then
  echo "test.sh: AddressSanitizer + UndefinedBehaviorSanitizer pass (scripts/sanitize.sh)"
  bash scripts/sanitize.sh
fi
