// Validation case `stopping_rule`: both solves stop where their tolerance says. At the cold-started
// impact of the convergence case each solve is rerun at tolerances spread over its errors and must
// stop at the first iteration, from min_iterations on, whose error is at or below the tolerance
// (BK17 Algorithms 2 and 3; docs/validation.md#stopping_rule).
#pragma once
#include "sph/jacobi_update.h"
#include "sph/solve_report.h"
#include "validation/case_result.h"

namespace gsph::validation {

// The iteration at which a solve whose errors are `history` (e_1, e_2, ... after its initial
// error e_0) must stop at `tolerance`: the first k >= min_iterations with e_k <= tolerance, or
// max_iterations; -1 when the history ends first.
int required_stop(const sph::SolveReport& history, const sph::JacobiSolveSettings& solve,
                  double tolerance);

CaseResult run_stopping_rule(const CaseOptions& options);

}  // namespace gsph::validation
