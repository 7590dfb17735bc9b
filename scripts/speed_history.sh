#!/usr/bin/env bash
# Regenerates results/speed_history.png and results/speed_history.md: the largest particle speed
# per step of the bench dam breaks (cases/bench/dam_break_{7k,59k,118k}.json, 1 s each, and the
# 59k one with the particle volume (2r)^3 instead of the reference's 0.8 (2r)^3; the speed sets
# the CFL step count) against the scene's physical speeds, beside the reference implementation's
# histories of docs/findings/data/ (measured separately; see its README).
# About 3 minutes on 2 idle cores. Usage: scripts/speed_history.sh [--no-build]
set -euo pipefail
cd "$(dirname "$0")/.."
export OMP_WAIT_POLICY=${OMP_WAIT_POLICY:-passive}
case "${1:-}" in
  ""|--no-build) [ $# -le 1 ] || { echo "speed_history.sh: one optional argument, --no-build" >&2; exit 2; } ;;
  *) echo "speed_history.sh: unknown argument $1 (usage: scripts/speed_history.sh [--no-build])" >&2; exit 2 ;;
esac
if [ "${1:-}" != "--no-build" ]; then
  bash scripts/deps.sh
  bash scripts/build.sh
fi
runs=runs/speed_history
rm -rf "$runs"
mkdir -p "$runs" results
args=()
for size in 7k 59k 118k; do
  echo "speed_history: dam_break_$size, 1 s"
  build/src/app/gsph run "cases/bench/dam_break_$size.json" -o "$runs/$size" --quiet > "$runs/$size.summary.json"
  args+=("$size=$runs/$size/stats.csv")
done
echo "speed_history: dam_break_59k with fluid.particle_volume_factor=1, 1 s"
build/src/app/gsph run cases/bench/dam_break_59k.json -o "$runs/59k_volume_1" --quiet \
  --set fluid.particle_volume_factor=1 > "$runs/59k_volume_1.summary.json"
args+=("59k, volume (2r)^3=$runs/59k_volume_1/stats.csv")
reference=()
for file in docs/findings/data/reference_dam_break_59k_*.csv; do
  [ -e "$file" ] || continue
  name=$(basename "$file" .csv)
  reference+=("59k ${name#reference_dam_break_59k_}=$file")
done
[ ${#reference[@]} -gt 0 ] && args+=(--reference "${reference[@]}")
/usr/bin/python3 scripts/plots/speed_history.py results/speed_history "${args[@]}"
