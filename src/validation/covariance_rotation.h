// The covariance_rotation validation case (docs/validation.md#covariance_rotation): rigid rotation
// L = skew(omega e_z). Implicit Euler's closed form after N steps, and the observed orders of
// convergence of implicit Euler (1) and Cayley (2) against the exact rotation.
#pragma once
#include "validation/case_result.h"

namespace gsph::validation {

CaseResult run_covariance_rotation(const CaseOptions& options);

}  // namespace gsph::validation
