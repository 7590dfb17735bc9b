// Validation case `free_fall`: a block of fluid with no boundary under gravity
// (cases/free_fall.json). Internal forces cancel pairwise, so the centre of mass follows the
// integrator's own discrete trajectory; the motion relative to the centre of mass is measured.
#pragma once
#include "validation/case_result.h"

namespace gsph::validation {

struct FreeFallMetrics {
  double discrete_trajectory_error = 0;  // |x_com - x_N| / |x_N - x0|, symplectic Euler x_N
  double first_order_ratio = 0;          // |x_com - (x0 + v0 t + g t^2/2)| / (|g| dt t / 2)
  double max_rms_relative_speed_m_s = 0;  // max over steps of the RMS speed relative to the com
  double com_speed_m_s = 0;               // |v_com| at the end
};

// The CFL-stepped fall (measure_cfl_free_fall): steps, retaken attempts, steps below max_dt.
struct CflFallMetrics {
  long steps = 0;
  long retakes = 0;
  long cfl_limited_steps = 0;
  double max_cfl_over_bound = 0;  // largest accepted CFL number over the bound
};
CflFallMetrics measure_cfl_free_fall();

// position_jitter_m: uniform per-coordinate jitter of the initial lattice (0 = exact lattice).
FreeFallMetrics measure_free_fall(double position_jitter_m);

CaseResult run_free_fall(const CaseOptions& options);

}  // namespace gsph::validation
