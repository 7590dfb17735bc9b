// Validation case `convergence`: the paper's Fig. 4 setting (cases/convergence.json): a falling
// block that hits the floor; at step 120 both solves are started cold (no warm start) so that each
// has an error above its tolerance to remove, and their per-iteration errors are recorded.
#pragma once
#include <vector>

#include "sph/solve_report.h"
#include "validation/case_result.h"

namespace gsph::validation {

struct ConvergenceMetrics {
  sph::SolveReport divergence;       // step 120, cold start: initial error and per-iteration history
  sph::SolveReport density;
  double divergence_warm_initial_percent = 0;  // the same step with the case's warm start
  double density_warm_initial_percent = 0;
  double divergence_tolerance_percent = 0, density_tolerance_percent = 0;
};

// Steps the shipped case to step - 1, then takes step `step` with both warm starts off.
ConvergenceMetrics measure_convergence(long step);
CaseResult run_convergence(const CaseOptions& options);

}  // namespace gsph::validation
