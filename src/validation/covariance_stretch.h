// The covariance_stretch validation case (docs/validation.md#covariance_stretch): trace-free
// velocity gradients (pure strain diag(a, -a, 0) and a general one). The paper's implicit Euler
// changes det Sigma at second order; log(det Sigma_N / det Sigma_0) is compared with its leading
// term N dt^2 tr(L^2).
#pragma once
#include "validation/case_result.h"

namespace gsph::validation {

CaseResult run_covariance_stretch(const CaseOptions& options);

}  // namespace gsph::validation
