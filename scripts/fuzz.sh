#!/usr/bin/env bash
# Builds one libFuzzer target (clang, -fsanitize=fuzzer,address,undefined) into build-fuzz/ and
# fuzzes it for SECONDS. New inputs go to build-fuzz/NAME-corpus (the committed seed corpus in
# validation/fuzz/corpus/NAME is read, not written); crashes go to build-fuzz/NAME-artifacts/.
# A finding, once fixed, is copied into validation/fuzz/corpus/NAME as a regression input.
# Usage: scripts/fuzz.sh ply_reader|case_file|transforms SECONDS [extra libFuzzer flags]
set -euo pipefail
cd "$(dirname "$0")/.."
name=${1:?usage: scripts/fuzz.sh NAME SECONDS}
seconds=${2:?usage: scripts/fuzz.sh NAME SECONDS}
shift 2

# Only the sources the reader needs: a fuzz build stays a few files, not the whole project.
case "$name" in
  ply_reader) sources=(src/io/ply_reader.cpp src/io/ply_header.cpp src/core/errors.cpp) ;;
  case_file) sources=(src/output/case_file.cpp src/sim/case_settings.cpp src/render/render_settings.cpp
                      src/render/camera.cpp src/io/case_reader.cpp src/core/errors.cpp
                      src/core/settings_fields.cpp) ;;
  transforms) sources=(src/render/camera.cpp src/core/errors.cpp src/core/settings_fields.cpp) ;;
  *) echo "fuzz.sh: unknown target '$name' (ply_reader, case_file, transforms)" >&2; exit 2 ;;
esac
command -v clang++ >/dev/null || { echo "fuzz.sh: clang++ missing; run scripts/deps.sh" >&2; exit 2; }

out=build-fuzz
mkdir -p "$out/$name-corpus" "$out/$name-artifacts"
binary="$out/$name"
target="validation/fuzz/${name}_fuzz.cpp"
rebuild=0
[ -x "$binary" ] || rebuild=1
for f in "$target" "${sources[@]}" src/*/*.h; do
  [ "$f" -nt "$binary" ] && rebuild=1 && break
done
if [ "$rebuild" = 1 ]; then
  echo "fuzz.sh: building $binary"
  clang++ -std=c++20 -O1 -g -fno-omit-frame-pointer \
    -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined \
    -Isrc -isystem /usr/include/eigen3 "$target" "${sources[@]}" -o "$binary"
fi
dict=()
[ -f "validation/fuzz/$name.dict" ] && dict=(-dict="validation/fuzz/$name.dict")
# 1 GiB: a reader that allocates what a header merely claims is a finding, not a slow run.
"./$binary" -max_total_time="$seconds" -rss_limit_mb=1024 -timeout=10 -print_final_stats=1 \
  -artifact_prefix="$out/$name-artifacts/" "${dict[@]}" "$@" \
  "$out/$name-corpus" "validation/fuzz/corpus/$name"
