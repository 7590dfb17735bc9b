// The outcome of one iterative pressure solve (divergence-free or constant-density): iterations,
// errors and the per-iteration residual history that the convergence plots (paper Fig. 4) show.
#pragma once
#include <vector>

namespace gsph::sph {

struct SolveReport {
  int iterations = 0;
  double initial_error_percent = 0;  // before the first iteration (after the warm start)
  double final_error_percent = 0;    // after the last iteration
  bool converged = false;            // final error <= tolerance
  // history_percent[k] = average error after iteration k+1 (size = iterations).
  std::vector<double> history_percent;
};

}  // namespace gsph::sph
