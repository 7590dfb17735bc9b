#include "validation/convergence.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "io/atomic_file.h"
#include "sim/simulation.h"
#include "validation/case_files.h"
#include "validation/ensemble.h"

namespace gsph::validation {

namespace {

// The reference implementation's iteration cap (SPlisHSPlasH maxIterations = 100); the case file
// allows 1000, so a solve that needs more than 100 is not stopped by the cap it is judged against.
constexpr int kReferenceIterationCap = 100;

// Largest e_k / e_{k-1} over the iterations, e_0 the error the solve starts from.
double worst_iteration_ratio(const sph::SolveReport& report) {
  double worst = 0, previous = report.initial_error_percent;
  for (double e : report.history_percent) {
    worst = std::max(worst, previous > 0 ? e / previous : (e > 0 ? 1e300 : 0.0));
    previous = e;
  }
  return report.history_percent.empty() ? 1e300 : worst;
}

// (e_N / e_0)^(1/N): the mean factor by which one iteration lowers the error.
double mean_contraction(const sph::SolveReport& report) {
  if (report.history_percent.empty() || report.initial_error_percent <= 0) return 1e300;
  return std::pow(report.history_percent.back() / report.initial_error_percent,
                  1.0 / static_cast<double>(report.history_percent.size()));
}

void append_history(std::string& csv, const char* solve, const sph::SolveReport& report) {
  char line[96];
  std::snprintf(line, sizeof line, "%s,0,%.9g\n", solve, report.initial_error_percent);
  csv += line;
  for (std::size_t k = 0; k < report.history_percent.size(); ++k) {
    std::snprintf(line, sizeof line, "%s,%zu,%.9g\n", solve, k + 1, report.history_percent[k]);
    csv += line;
  }
}

}  // namespace

ConvergenceMetrics measure_convergence(long step) {
  const sim::CaseSettings settings = load_shipped_case("convergence");
  sim::Simulation simulation(settings, ensemble_start(settings));
  while (simulation.step_count() < step - 1) simulation.step();
  ConvergenceMetrics m;
  m.divergence_tolerance_percent = settings.solver.divergence.max_divergence_error_percent;
  m.density_tolerance_percent = settings.solver.density.max_density_error_percent;
  const sim::SimulationState before = simulation.save_state();
  // The case's own step (warm-started), for the record.
  const sim::StepStats& warm = simulation.step();
  m.divergence_warm_initial_percent = warm.divergence.initial_error_percent;
  m.density_warm_initial_percent = warm.density.initial_error_percent;
  // The same step from the same state with both warm starts off: the solves start from zero
  // pressure (BK17 Algorithm 2 and 3 without Sec. 4.3's warm start).
  sim::CaseSettings cold_settings = settings;
  cold_settings.solver.divergence.warm_start_factor = 0;
  cold_settings.solver.density.warm_start_factor = 0;
  sim::Simulation cold(cold_settings, ParticleSet{});
  cold.restore_state(before);
  const sim::StepStats& stats = cold.step();
  m.divergence = stats.divergence;
  m.density = stats.density;
  return m;
}

CaseResult run_convergence(const CaseOptions& options) {
  CaseResult r;
  r.name = "convergence";
  const long step = 120;  // the paper's Fig. 4 frame (one frame per step at dt = 1e-3 s)
  const ConvergenceMetrics m = measure_convergence(step);
  for (const auto& [name, report, tolerance, warm_initial] :
       {std::tuple{"divergence", m.divergence, m.divergence_tolerance_percent,
                   m.divergence_warm_initial_percent},
        std::tuple{"density", m.density, m.density_tolerance_percent,
                   m.density_warm_initial_percent}}) {
    const std::string k = std::string(name) + ".";
    const std::string cite = " (docs/validation.md#convergence)";
    r.at_least(k + "initial_error_percent", report.initial_error_percent, tolerance,
               "the cold-started solve has work to do: starts above the tolerance" + cite);
    r.at_most(k + "worst_error_ratio_per_iteration", worst_iteration_ratio(report), 1.0,
              "paper Fig. 4: the error falls in every iteration; catches a wrong factor, "
              "sign or over-relaxation" + cite);
    r.at_most(k + "iterations", static_cast<double>(report.iterations), kReferenceIterationCap,
              "reaches the tolerance within SPlisHSPlasH's cap of 100 (the case allows 1000)" +
                  cite);
    const double final_error = report.history_percent.empty() ? report.initial_error_percent
                                                              : report.history_percent.back();
    r.report(k + "final_error_percent", final_error, "after the last iteration");
    r.report(k + "mean_contraction_per_iteration", mean_contraction(report), "(e_N / e_0)^(1/N)");
    r.report(k + "warm_started_initial_error_percent", warm_initial,
             "the case's own step 120, with the warm start");
  }
  if (!options.report_dir.empty()) {
    std::string csv = "solve,iteration,error_percent\n";  // iteration 0: the error it starts from
    append_history(csv, "divergence", m.divergence);
    append_history(csv, "density", m.density);
    const std::string path = options.report_dir + "/convergence_step120.csv";
    io::write_file_atomically(path, csv);
    r.notes.push_back("per-iteration history (cold start): " + path);
  }
  return r;
}

}  // namespace gsph::validation
