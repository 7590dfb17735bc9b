#!/usr/bin/env bash
# Build + every test: installs dependencies, builds (Release, asserts on), runs ctest.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/deps.sh
bash scripts/build.sh
cd build
# Cases labelled known_failure (open defects, see README "Status") run with `ctest -L known_failure`.
ctest --output-on-failure -j "$(nproc)" -LE known_failure "$@"
