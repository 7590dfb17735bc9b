// Validation case `convergence`: the paper's Fig. 4 setting (cases/convergence.json): a falling
// block that hits the floor; at step 120 the per-iteration errors of both solves are recorded.
#pragma once
#include <vector>

#include "validation/cases/case_result.h"

namespace gsph::validation {

struct ConvergenceMetrics {
  std::vector<double> divergence_history_percent;  // after each iteration, step 120
  std::vector<double> density_history_percent;
  double divergence_initial_percent = 0;  // before the first iteration (after the warm start)
  double density_initial_percent = 0;
  double divergence_tolerance_percent = 0, density_tolerance_percent = 0;
};

ConvergenceMetrics measure_convergence(long step);
CaseResult run_convergence(const CaseOptions& options);

}  // namespace gsph::validation
