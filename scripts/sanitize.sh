#!/usr/bin/env bash
# AddressSanitizer + UndefinedBehaviorSanitizer build of the unit tests and the fuzz-corpus replays
# (build-sanitize/, -O1 -g1: line tables are enough for the reports and compile about a fifth
# faster than -g), then runs them: any sanitizer report fails the test that raised it.
# The validation cases (minutes each under the sanitizers) are left to the normal build.
# Usage: scripts/sanitize.sh [extra ctest arguments]
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/deps.sh
# The unit-test executables marked SANITIZE and the fuzz replays (validation/CMakeLists.txt).
targets=(sanitize_tests)
extra=()
[ "${CI:-}" = "true" ] && extra+=(-DGSPH_WERROR=ON)
cmake -S . -B build-sanitize -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1" \
  -DGSPH_SANITIZE=ON "${extra[@]}" >/dev/null
cmake --build build-sanitize -j "$(nproc)" --target "${targets[@]}"
# halt_on_error: the first report fails the test; leak checking stays on (the default).
export ASAN_OPTIONS=halt_on_error=1:detect_stack_use_after_return=1
export UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1
cd build-sanitize
# Only the executables built above: tests of the others register as *_NOT_BUILT, and the
# script-driven checks (bad inputs, plots, ParaView) run the normal build's programs.
ctest --output-on-failure -j "$(nproc)" -L unit \
  -E "NOT_BUILT|^BadInputs|^FullDisk|^PlotScripts|^ParaView|^InfoCommand|^App" "$@"
