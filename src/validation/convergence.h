// Validation case `convergence`: the paper's Fig. 4 setting (cases/convergence.json): a falling
// block that hits the floor. At the impact both solves are started cold (no warm start) with
// errors far above the tolerance, run to a tight tolerance, and the contraction per iteration they
// reach is compared with the spectral radius of the Jacobi iteration assembled from the same state
// (docs/validation.md#convergence). The paper's frame 120 is kept as a reported variant.
#pragma once
#include <vector>

#include "reference/jacobi_spectrum.h"
#include "sph/solve_report.h"
#include "sim/simulation.h"
#include "validation/case_result.h"
#include "validation/density_solve_capture.h"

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

// The step at which the block (released 0.05 m above the floor, cases/convergence.json) hits the
// floor: cold-started, both solves start above 10x their tolerance (0.25 % and 0.12 %).
constexpr long kImpactStep = 103;
// 1e-6 of the paper's 0.01 %: both solves then take more than 50 iterations from the impact.
constexpr double kTightTolerancePercent = 1e-8;

// `settings` with both warm starts off (BK17 Algorithms 2 and 3 from zero pressure), and with both
// tolerances at kTightTolerancePercent.
sim::CaseSettings cold(sim::CaseSettings settings);
sim::CaseSettings cold_and_tight(const sim::CaseSettings& settings);
// Steps `simulation` (of cases/convergence.json) to just before the impact and captures the impact
// step's two solves, cold-started at the tight tolerance.
CapturedStep capture_cold_impact(sim::Simulation& simulation);

// One of the captured solves rerun on its inputs, on `fluid` (a copy of c.fluid): deterministic,
// the same iterates on every rerun.
sph::SolveReport rerun_solve(const CapturedDensitySolve& c, const sim::CaseSettings& settings,
                             bool divergence, ParticleSet& fluid);

ConvergenceMetrics measure_convergence();
CaseResult run_convergence(const CaseOptions& options);

}  // namespace gsph::validation
