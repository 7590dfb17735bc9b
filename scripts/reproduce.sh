#!/usr/bin/env bash
# Regenerates results/ from the code as it is: every validation case's metrics (with the report
# files the cases write) and the case-file reference. Figures of individual cases are written by
# the cases themselves into results/validation/ (CSV) for plotting.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/deps.sh
bash scripts/build.sh
mkdir -p results/validation
gsph=build/src/app/gsph
"$gsph" info --case-reference > results/case_reference.md
start=$(date +%s)
status=0
"$gsph" validate --json --report results/validation > results/validation/metrics.jsonl || status=$?
/usr/bin/python3 scripts/validation_table.py results/validation/metrics.jsonl > results/validation.md
echo "reproduce: $(( $(date +%s) - start )) s for the validation cases; results in results/ (exit $status)"
exit $status
