#!/usr/bin/env bash
# Measures the rendering fidelity (docs/findings/rendering_fidelity.md) of covariance models and
# looks over whole runs: each variant is a `gsph run` of cases/default.json at its 640 x 480 (or
# --width W, 3/4 W high) with render.fidelity.enabled and a PNG every 10 steps; every given
# trained scene runs the same way with scene.prepare.up=-y and --scene-across particles across
# (100). Keeps case.json, stats.csv, summary.json, fidelity.csv and the frames (the VTK series and
# the archive are deleted), then writes the table (stdout; with --results also results/fidelity.md,
# the default case's fidelity.csv files in results/fidelity/ and its montage).
#   scripts/fidelity_study.sh [-o DIR] [--end S] [--scene-end S] [--variants "a b ..."] [--width W] [--results]
#                             [--scene A.ply ...] [--scene-across N]
# Variants: paper (the implicit-Euler flow update and the nearest-seed colour rule, as the paper),
# the stretch limit's anisotropy 2 or cap 1.5 r, relaxation toward r^2 I (tau 50 or 10 ms), Yu & Turk,
# relaxation toward Yu & Turk (tau 20 ms), and default (cases/default.json as it is).
set -euo pipefail
cd "$(dirname "$0")/.."
export OMP_WAIT_POLICY=${OMP_WAIT_POLICY:-passive}
out=runs/fidelity end=0.6 scene_end=0.5 scene_across=100 width=640 write_results=0
variants="paper flow_anisotropy_2 flow_cap_1.5r relax_isotropic_50ms relax_isotropic_10ms yu_turk relax_yu_turk_20ms default"
scenes=()
usage() { sed -n '2,14p' "$0" | sed 's/^# \{0,1\}//' >&2; exit 2; }
while [ $# -gt 0 ]; do
  case "$1" in
    -o) out=${2:?-o needs a directory}; shift 2 ;;
    --end) end=${2:?--end needs seconds}; shift 2 ;;
    --scene-end) scene_end=${2:?--scene-end needs seconds}; shift 2 ;;
    --variants) variants=${2:?--variants needs names}; shift 2 ;;
    --results) write_results=1; shift ;;
    --width) width=${2:?--width needs pixels}; shift 2 ;;
    --scene-across) scene_across=${2:?--scene-across needs a count}; shift 2 ;;
    --scene) scenes+=("${2:?--scene needs a .ply}"); shift 2 ;;
    -h|--help) usage ;;
    *) echo "fidelity_study.sh: unknown argument $1" >&2; usage ;;
  esac
done
for ply in "${scenes[@]}"; do [ -f "$ply" ] || { echo "fidelity_study.sh: $ply: not a file" >&2; exit 2; }; done
[ -x build/src/app/gsph ] || { bash scripts/deps.sh && bash scripts/build.sh; }

# The --set arguments of a variant.
variant_sets() {
  case "$1" in
    default) ;;
    paper) echo "covariance.model=flow scene.filling.seed_appearance=nearest" ;;
    flow_anisotropy_2) echo "covariance.model=flow covariance.stretch_limit.max_anisotropy=2" ;;
    flow_cap_1.5r) echo "covariance.model=flow covariance.stretch_limit.max_axis_over_support_radius=0.375" ;;
    relax_isotropic_50ms) echo "covariance.model=relax_to_isotropic covariance.relaxation_time_s=0.05" ;;
    relax_isotropic_10ms) echo "covariance.model=relax_to_isotropic covariance.relaxation_time_s=0.01" ;;
    yu_turk) echo "covariance.model=yu_turk" ;;
    relax_yu_turk_20ms) echo "covariance.model=relax_to_yu_turk covariance.relaxation_time_s=0.02" ;;
    *) echo "fidelity_study.sh: unknown variant $1" >&2; exit 2 ;;
  esac
}

run_one() {  # name end extra-sets...
  local dir="$out/$1" end_s=$2
  shift 2
  echo "fidelity_study: $dir" >&2
  build/src/app/gsph run cases/default.json -o "$dir" --overwrite --quiet \
    --set "render.width_px=$width" --set "render.height_px=$((width * 3 / 4))" --set render.frame_interval_steps=10 \
    --set render.video=false --set render.fidelity.enabled=true --set "time.end_time_s=$end_s" "$@" >/dev/null
  rm -rf "$dir/vtk" "$dir/run_frames" "$dir/run.h5"
  dirs+=("$dir")
}

dirs=()
default_dirs=()
for v in $variants; do
  sets=()
  for s in $(variant_sets "$v"); do sets+=(--set "$s"); done
  run_one "default_$v" "$end" "${sets[@]}"
  default_dirs+=("$out/default_$v")
  for ply in "${scenes[@]}"; do
    run_one "$(basename "$ply" .ply)_$v" "$scene_end" --set "scene.ply=$(realpath "$ply")" \
      --set scene.prepare.up=-y --set "scene.particles_across=$scene_across" "${sets[@]}"
  done
done
/usr/bin/python3 scripts/fidelity_table.py "${dirs[@]}"
if [ "$write_results" -eq 1 ]; then
  rm -rf results/fidelity
  {
    echo "# Rendering fidelity of the covariance models"
    echo
    echo "\`scripts/fidelity_study.sh --results\` (cases/default.json to ${end} s, ${width} x $((width * 3 / 4)), a PNG every 10 steps;"
    echo "variants and findings: docs/findings/rendering_fidelity.md). Per-frame figures: results/fidelity/."
    echo
    /usr/bin/python3 scripts/fidelity_table.py "${default_dirs[@]}" --csv-dir results/fidelity
  } > results/fidelity.md
  # Before (the paper's update and seed rule) and after (the default case as it is), at the start,
  # the impact, the splash and the end.
  for v in paper default; do [ -d "$out/default_$v" ] || { echo "fidelity_study.sh: --results needs the paper and default variants" >&2; exit 2; }; done
  montage_runs=("$out/default_paper=paper" "$out/default_default=default")
  for ply in "${scenes[@]}"; do
    name=$(basename "$ply" .ply)
    montage_runs+=("$out/${name}_paper=$name paper" "$out/${name}_default=$name default")
  done
  /usr/bin/python3 scripts/montage.py results/fidelity/montage.png --times "0,0.15,0.21,0.35,$end" "${montage_runs[@]}"
fi
