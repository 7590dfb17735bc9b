#!/usr/bin/env bash
# Regenerates results/refinement/ and results/refinement.md: the refinement study (the
# refinement_* validation cases: hydrostatic pressure, dam-break front and height, shear-wave
# rate, covariance integrators), each error at three or four resolutions with its fitted order,
# the order theory expects and the check of one against the other, and a log-log plot per case
# (docs/validation.md#refinement). 22 minutes on 2 busy cores. Exit status: the cases'.
set -euo pipefail
cd "$(dirname "$0")/.."
export OMP_WAIT_POLICY=${OMP_WAIT_POLICY:-passive}
started=$(date +%s)
bash scripts/deps.sh
bash scripts/build.sh
out=results/refinement
mkdir -p "$out"
status=0
build/src/app/gsph validate --json --report "$out" \
  refinement_covariance refinement_viscous refinement_hydrostatic refinement_dam_break \
  > "$out/metrics.jsonl" || status=$?
/usr/bin/python3 scripts/plots/refinement_plots.py "$out" "$out/metrics.jsonl" "$out"
/usr/bin/python3 scripts/validation_table.py "$out/metrics.jsonl" results --title "Refinement study" \
  --script scripts/refinement.sh > results/refinement.md
echo "refinement: $(( $(date +%s) - started )) s; results in $out and results/refinement.md (exit $status)"
exit $status
