#include "validation/cases/convergence.h"

#include <algorithm>
#include <cstdio>
#include <string>

#include "io/atomic_file.h"
#include "sim/simulation.h"
#include "validation/cases/case_files.h"

namespace gsph::validation {

namespace {

double max_after_first(const std::vector<double>& history) {
  double worst = 0;
  for (std::size_t k = 1; k < history.size(); ++k) worst = std::max(worst, history[k]);
  return worst;
}

bool monotone(const std::vector<double>& history) {
  for (std::size_t k = 1; k < history.size(); ++k)
    if (history[k] > history[k - 1]) return false;
  return true;
}

}  // namespace

ConvergenceMetrics measure_convergence(long step) {
  const sim::CaseSettings settings = load_shipped_case("convergence");
  sim::Simulation simulation(settings);
  ConvergenceMetrics m;
  m.divergence_tolerance_percent = settings.solver.divergence.max_divergence_error_percent;
  m.density_tolerance_percent = settings.solver.density.max_density_error_percent;
  while (simulation.step_count() < step) {
    const sim::StepStats& stats = simulation.step();
    if (stats.step == step) {
      m.divergence_history_percent = stats.divergence.history_percent;
      m.density_history_percent = stats.density.history_percent;
      m.divergence_initial_percent = stats.divergence.initial_error_percent;
      m.density_initial_percent = stats.density.initial_error_percent;
    }
  }
  return m;
}

CaseResult run_convergence(const CaseOptions& options) {
  CaseResult r;
  r.name = "convergence";
  const long step = 120;  // the paper's Fig. 4 frame (one frame per step at dt = 1e-3 s)
  const ConvergenceMetrics m = measure_convergence(step);
  for (const auto& [name, history, tolerance] :
       {std::tuple{"divergence", m.divergence_history_percent, m.divergence_tolerance_percent},
        std::tuple{"density", m.density_history_percent, m.density_tolerance_percent}}) {
    const std::string k = std::string(name) + ".";
    r.at_least(k + "iterations", static_cast<double>(history.size()), 1,
               "the solve ran at step 120 (min_iterations >= 1)");
    const double final_error = history.empty() ? 1e300 : history.back();
    r.at_most(k + "final_error_percent", final_error, tolerance,
              "issue 3 / paper Fig. 4: ends below the tolerance (0.01 %)");
    r.at_most(k + "max_error_after_first_over_first",
              history.empty() ? 1e300 : max_after_first(history) / std::max(history.front(), 1e-300),
              1.0, "issue 3: no iteration's error exceeds the first one's");
    r.report(k + "monotone", monotone(history) ? 1.0 : 0.0, "1 if every iteration lowered the error");
    r.report(k + "first_error_percent", history.empty() ? 0 : history.front(), "after iteration 1");
  }
  if (!options.report_dir.empty()) {
    // Iteration 0: the error the solve starts from (after the warm start).
    std::string csv = "solve,iteration,error_percent\n";
    char line[96];
    std::snprintf(line, sizeof line, "divergence,0,%.9g\n", m.divergence_initial_percent);
    csv += line;
    for (std::size_t k = 0; k < m.divergence_history_percent.size(); ++k) {
      std::snprintf(line, sizeof line, "divergence,%zu,%.9g\n", k + 1, m.divergence_history_percent[k]);
      csv += line;
    }
    std::snprintf(line, sizeof line, "density,0,%.9g\n", m.density_initial_percent);
    csv += line;
    for (std::size_t k = 0; k < m.density_history_percent.size(); ++k) {
      std::snprintf(line, sizeof line, "density,%zu,%.9g\n", k + 1, m.density_history_percent[k]);
      csv += line;
    }
    const std::string path = options.report_dir + "/convergence_step120.csv";
    io::write_file_atomically(path, csv);
    r.notes.push_back("per-iteration history: " + path);
  }
  return r;
}

}  // namespace gsph::validation
