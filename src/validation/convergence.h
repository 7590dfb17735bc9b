// Validation case `convergence`: the paper's Fig. 4 setting (cases/convergence.json): a falling
// block that hits the floor. At the impact both solves are started cold (no warm start) with
// errors far above the tolerance, run to a tight tolerance, and the contraction per iteration they
// reach is compared with the spectral radius of the Jacobi iteration assembled from the same state
// (docs/validation.md#convergence). The paper's frame 120 is kept as a reported variant.
#pragma once
#include <vector>

#include "reference/jacobi_spectrum.h"
#include "sph/solve_report.h"
#include "validation/case_result.h"

namespace gsph::validation {

struct SolveConvergence {
  sph::SolveReport report;              // cold start, to the tight tolerance
  reference::JacobiSpectrum spectrum;   // of the relaxed Jacobi matrix on the final compressed set
  double measured_contraction = 0;      // e_N / e_(N-1), the last iteration's factor
  double last_ratio_change = 0;         // |e_N / e_(N-1) - e_(N-1) / e_(N-2)|
  double two_step_ratio_change = 0;     // |e_N / e_(N-1) - e_(N-2) / e_(N-3)|
  double contraction_band = 0;          // derived in convergence.cpp
  int iterations_to_case_tolerance = 0; // the first iteration at or below the case's tolerance
};

struct ConvergenceMetrics {
  long impact_step = 0;
  double tight_tolerance_percent = 0;
  SolveConvergence divergence, density;
  double divergence_warm_initial_percent = 0;  // the impact step with the case's warm start
  double density_warm_initial_percent = 0;
  double divergence_tolerance_percent = 0, density_tolerance_percent = 0;  // the case's
  // The paper's frame 120, cold-started at the case's tolerances (reported).
  sph::SolveReport divergence_frame120, density_frame120;
};

ConvergenceMetrics measure_convergence();
CaseResult run_convergence(const CaseOptions& options);

}  // namespace gsph::validation
