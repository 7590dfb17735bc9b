#!/usr/bin/env bash
# Configures and builds into build/ (Release). Used by run.sh, test.sh and reproduce.sh.
set -euo pipefail
cd "$(dirname "$0")/.."
extra=()
[ "${CI:-}" = "true" ] && extra+=(-DGSPH_WERROR=ON)
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release "${extra[@]}" >/dev/null
cmake --build build -j "$(nproc)"
