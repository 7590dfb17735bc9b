#!/usr/bin/env bash
# Build + every test: installs dependencies, builds (Release, asserts on), runs ctest, then the
# AddressSanitizer + UBSan build of the unit tests and fuzz-corpus replays (scripts/sanitize.sh).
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
if [ "${GSPH_SKIP_SANITIZE:-0}" != 1 ]; then
  echo "test.sh: AddressSanitizer + UndefinedBehaviorSanitizer pass (scripts/sanitize.sh)"
  bash scripts/sanitize.sh
fi
