// The covariance_shear validation case (docs/validation.md#covariance_shear): simple shear
// L = gamma e_x e_y^T on a particle lattice. L is nilpotent, so every integrator here is exact
// for any dt.
#pragma once
#include "validation/case_result.h"

namespace gsph::validation {

CaseResult run_covariance_shear(const CaseOptions& options);

}  // namespace gsph::validation
