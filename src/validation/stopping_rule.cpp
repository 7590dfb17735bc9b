#include "validation/stopping_rule.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "validation/case_files.h"
#include "validation/convergence.h"
#include "validation/ensemble.h"

namespace gsph::validation {

int required_stop(const sph::SolveReport& history, const sph::JacobiSolveSettings& solve,
                  double tolerance) {
  const std::vector<double>& e = history.history_percent;
  if (solve.min_iterations == 0 && history.initial_error_percent <= tolerance) return 0;
  for (int k = std::max(solve.min_iterations, 1); k <= static_cast<int>(e.size()); ++k)
    if (e[k - 1] <= tolerance || k >= solve.max_iterations) return k;
  return -1;
}

namespace {

// Tolerances per solve, spread log-evenly from the error before its earliest possible stop to its
// last error at the tight tolerance. A tolerance read as (1 + f) times itself stops a rerun early
// when some e_k falls in (tol, (1 + f) tol]: with errors falling by rho per iteration that window
// holds one with chance ln(1 + f) / ln(1 / rho) per tolerance (docs/validation.md#stopping_rule).
constexpr int kTolerances = 40;

struct StoppingRule {
  int mismatches = 0;       // reruns that stopped at another iteration than required
  int iterations_run = 0;   // the tight run's
  double average_ratio = 0; // (e_N / e_0)^(1/N): the mean fall per iteration
};

StoppingRule check_stopping_rule(const CapturedDensitySolve& c, const sim::CaseSettings& tight,
                                 bool divergence) {
  StoppingRule out;
  ParticleSet fluid = c.fluid;
  const sph::SolveReport history = rerun_solve(c, tight, divergence, fluid);
  const sph::JacobiSolveSettings& solve =
      divergence ? static_cast<const sph::JacobiSolveSettings&>(tight.solver.divergence)
                 : tight.solver.density;
  const std::vector<double>& e = history.history_percent;
  out.iterations_run = static_cast<int>(e.size());
  const std::size_t earliest = static_cast<std::size_t>(std::max(solve.min_iterations, 1));
  if (e.size() <= earliest || e.back() <= 0) {
    out.mismatches = kTolerances;
    return out;
  }
  out.average_ratio = std::pow(e.back() / history.initial_error_percent, 1.0 / e.size());
  const double high = earliest >= 2 ? e[earliest - 2] : history.initial_error_percent;
  const double low = e.back();
  for (int m = 0; m < kTolerances; ++m) {
    const double tolerance = high * std::pow(low / high, (m + 0.5) / kTolerances);
    sim::CaseSettings at = tight;
    if (divergence) at.solver.divergence.max_divergence_error_percent = tolerance;
    else at.solver.density.max_density_error_percent = tolerance;
    ParticleSet rerun_fluid = c.fluid;
    const sph::SolveReport report = rerun_solve(c, at, divergence, rerun_fluid);
    out.mismatches += report.iterations != required_stop(history, solve, tolerance) ? 1 : 0;
  }
  return out;
}

}  // namespace

CaseResult run_stopping_rule(const CaseOptions&) {
  CaseResult r;
  r.name = "stopping_rule";
  const sim::CaseSettings settings = load_shipped_case("convergence");
  sim::Simulation simulation(settings, ensemble_start(settings));
  const CapturedStep captured = capture_cold_impact(simulation);
  const sim::CaseSettings tight = cold_and_tight(settings);
  for (const auto& [name, c, divergence] :
       {std::tuple{"divergence", &captured.divergence, true},
        std::tuple{"density", &captured.density, false}}) {
    const StoppingRule s = check_stopping_rule(*c, tight, divergence);
    const std::string k = std::string(name) + ".";
    r.at_most(k + "stopping_mismatches", s.mismatches, 0,
              "reruns at " + std::to_string(kTolerances) + " tolerances spread over the solve's "
              "errors each stop at the first iteration from min_iterations on at or below their "
              "tolerance (BK17 Algorithms 2 and 3; docs/validation.md#stopping_rule)");
    r.report(k + "iterations_to_tight_tolerance", s.iterations_run, "the history the reruns are judged by");
    r.report(k + "mean_error_ratio_per_iteration", s.average_ratio,
             "(e_N / e_0)^(1/N): sets the chance a scaled tolerance is seen");
  }
  return r;
}

}  // namespace gsph::validation
