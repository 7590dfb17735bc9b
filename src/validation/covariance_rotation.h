// The covariance_rotation validation case (docs/validation.md#covariance_rotation): rigid rotation
// L = skew(omega e_z). Implicit Euler's closed form after N steps, and the observed orders of
// convergence of implicit Euler (1) and Cayley (2) against the exact rotation.
#pragma once
#include "gaussian/covariance_update.h"
#include "validation/case_result.h"

namespace gsph::validation {

// Relative Frobenius error of Sigma after `steps` steps of `dt` of the rotation against the exact
// rotation exp(L t) Sigma0 exp(L t)^T.
double error_vs_exact_rotation(gaussian::CovarianceIntegrator integrator, double dt, int steps);

CaseResult run_covariance_rotation(const CaseOptions& options);

}  // namespace gsph::validation
