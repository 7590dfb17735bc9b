#!/usr/bin/env bash
# Regenerates results/ from the code as it is: every validation case's metrics (with the report
# files the cases write), their plots (scripts/plots/), the paper's Figs. 2-4 and the case-file
# reference. The exit status is the validation's (or the figure run's when only that fails).
set -euo pipefail
cd "$(dirname "$0")/.."
# Waiting OpenMP threads sleep instead of spinning: spinning barriers cost about 3x on a shared or
# oversubscribed machine (measured, results/performance.md); set OMP_WAIT_POLICY to override.
export OMP_WAIT_POLICY=${OMP_WAIT_POLICY:-passive}
started=$(date +%s)
bash scripts/deps.sh
bash scripts/build.sh
mkdir -p results/validation
gsph=build/src/app/gsph
python=/usr/bin/python3
"$gsph" info --case-reference > results/case_reference.md
start=$(date +%s)
status=0
# The baseline of `gsph validate --baseline`: every case as member 0 and 8 perturbed members
# (docs/validation.md#baseline), the cases one per core; about an hour on 2 cores. It exits with 1
# when a check fails in a case (today: the known failures).
bash scripts/baseline.sh --report results/validation || status=$?
echo "reproduce: $(( $(date +%s) - start )) s for the validation cases (exit $status)"

"$python" scripts/plots/validation_plots.py results/validation results/validation
if [ -f results/validation/convergence_impact.csv ]; then
  "$python" scripts/plots/fig4_convergence.py results/validation/convergence_impact.csv --out-dir results
else
  echo "reproduce: no results/validation/convergence_impact.csv, Fig. 4 skipped"
fi
if [ -f results/validation/filling_ablation.csv ]; then
  "$python" scripts/plots/fig2_ablation.py results/validation --out-dir results
else
  echo "reproduce: no results/validation/filling_ablation.csv, Fig. 2 skipped"
fi
# Fig. 3: frames of the default scene; a fresh directory so no frame of an older run is picked.
rm -rf runs/reproduce_default
run_status=0
"$gsph" run cases/default.json -o runs/reproduce_default --quiet || run_status=$?
if [ "$run_status" -eq 0 ]; then
  "$python" scripts/plots/fig3_frames.py runs/reproduce_default --out results/fig3_frames.png
else
  echo "reproduce: gsph run cases/default.json failed (exit $run_status), Fig. 3 skipped"
  [ "$status" -ne 0 ] || status=$run_status
fi

"$python" scripts/validation_table.py results/validation/metrics.jsonl > results/validation.md
echo "reproduce: $(( $(date +%s) - started )) s in total; results in results/ (exit $status)"
exit $status
