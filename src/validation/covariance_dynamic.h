// The covariance_dynamic case (docs/validation.md#covariance_dynamic): a small DFSPH dam break
// drives the covariance update with the paper's plain gradient; the distribution of
// det Sigma / det Sigma0 at the end is reported for the three integrators; each integrator's
// determinant is judged against the product of its step matrices' determinants.
#pragma once
#include "validation/case_result.h"

namespace gsph::validation {

CaseResult run_covariance_dynamic(const CaseOptions& options);

}  // namespace gsph::validation
