// Validation case `momentum`: random velocities, no gravity, no boundary (cases/momentum.json);
// pressure, viscosity and XSPH are pairwise antisymmetric, so total linear momentum is conserved.
#pragma once
#include "validation/case_result.h"

namespace gsph::validation {

struct MomentumMetrics {
  double max_momentum_change_per_step = 0;  // max_k |P_k - P_{k-1}| / sum m |v|
  double angular_momentum_drift = 0;        // |L_end - L_0| / sum m |x - c| |v| at the start
};

MomentumMetrics measure_momentum();
CaseResult run_momentum(const CaseOptions& options);

}  // namespace gsph::validation
