#include "validation/convergence.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "io/atomic_file.h"
#include "reference/direct_solve.h"
#include "sim/simulation.h"
#include "sph/density_solve.h"
#include "sph/divergence_solve.h"
#include "sph/pressure_update.h"
#include "validation/case_files.h"
#include "validation/density_solve_capture.h"
#include "validation/ensemble.h"

namespace gsph::validation {

namespace {

constexpr long kPaperFrame = 120;  // the paper's Fig. 4 (one frame per step at dt = 1e-3 s)
// The round-off of the error measure: a rate's rounding (~1e-16 of its ~30 terms, ~1e-14 kg/m^3
// at the impact's rates) against the compressed particles' errors at 1e-8 % (1e-6 kg/m^3 on
// average) is ~1e-8 of a ratio; the floor is taken far above it.
constexpr double kRatioRoundOff = 1e-5;

// Largest e_k / e_{k-1} over the iterations, e_0 the error the solve starts from.
double worst_iteration_ratio(const sph::SolveReport& report) {
  double worst = 0, previous = report.initial_error_percent;
  for (double e : report.history_percent) {
    worst = std::max(worst, previous > 0 ? e / previous : (e > 0 ? 1e300 : 0.0));
    previous = e;
  }
  return report.history_percent.empty() ? 1e300 : worst;
}

int first_iteration_at_or_below(const sph::SolveReport& report, double tolerance) {
  for (std::size_t k = 0; k < report.history_percent.size(); ++k)
    if (report.history_percent[k] <= tolerance) return static_cast<int>(k + 1);
  return -1;
}

// The set of particles still compressed at the end of the solve: the compression-only update acts
// on those alone, so once that set stops changing the errors on it follow the linear iteration
// M = I - omega D^-1 A_CC.
std::vector<char> compressed_at_end(const CapturedDensitySolve& c, const sim::CaseSettings& settings,
                                    bool divergence, sph::SolveReport& report) {
  ParticleSet fluid = c.fluid;
  const std::size_t n = fluid.size();
  report = rerun_solve(c, settings, divergence, fluid);
  std::vector<double> rate(n);
  sph::compute_density_rate(fluid, c.pairs(), rate);
  std::vector<char> compressed(n);
  const sph::NeighborList& boundary = c.neighbors.boundary;
  for (std::size_t i = 0; i < n; ++i) {
    const auto index = static_cast<Index>(i);
    const int neighbours = static_cast<int>(c.neighbors.fluid.count(index) +
                                            (boundary.offsets.empty() ? 0 : boundary.count(index)));
    compressed[i] = divergence ? neighbours >= settings.solver.divergence.min_neighbors && rate[i] > 0
                               : fluid.density_kg_m3[i] + c.dt_s * rate[i] - c.rest_density_kg_m3 > 0;
  }
  return compressed;
}

// Measured against predicted: the last iteration's factor e_N / e_(N-1) against the spectral radius
// rho of M on the final compressed set, with omega the case's relaxation (not the solver's). After
// the set settles the ratios approach rho as a theta^k, theta = the subdominant ratio of M, so the
// last one is within |r_N - r_(N-1)| theta / (1 - theta) of its limit, or, from every second
// ratio, |r_N - r_(N-2)| theta^2 / (1 - theta^2): the larger, because a mode of M near -theta makes
// the one-step change alternate small and large; plus the Lanczos bound of rho and the round-off.
SolveConvergence analyse(const CapturedDensitySolve& c, const sim::CaseSettings& settings, bool divergence,
                         double case_tolerance) {
  SolveConvergence out;
  const std::vector<char> compressed = compressed_at_end(c, settings, divergence, out.report);
  const reference::DensitySystem system = reference::assemble_system(c.fluid, c.pairs());
  const double omega = divergence ? settings.solver.divergence.relaxation : settings.solver.density.relaxation;
  out.spectrum = reference::jacobi_spectrum(system, compressed, omega);
  const std::vector<double>& e = out.report.history_percent;
  const std::size_t n = e.size();
  out.iterations_to_case_tolerance = first_iteration_at_or_below(out.report, case_tolerance);
  if (n < 4) {
    out.measured_contraction = 1e300;
    return out;
  }
  const double last = e[n - 1] / e[n - 2], before = e[n - 2] / e[n - 3], two_before = e[n - 3] / e[n - 4];
  out.measured_contraction = last;
  out.last_ratio_change = std::abs(last - before);
  out.two_step_ratio_change = std::abs(last - two_before);
  const double theta = std::min(out.spectrum.subdominant_ratio(), 0.999);
  out.contraction_band = std::max(out.last_ratio_change * theta / (1 - theta),
                                  out.two_step_ratio_change * theta * theta / (1 - theta * theta)) +
                         out.spectrum.spectral_radius_bound() + kRatioRoundOff;
  return out;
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

sph::SolveReport rerun_solve(const CapturedDensitySolve& c, const sim::CaseSettings& settings,
                             bool divergence, ParticleSet& fluid) {
  sph::SolveScratch scratch;
  if (divergence)
    return sph::solve_divergence(fluid, c.pairs(), c.factor, c.dt_s, c.rest_density_kg_m3,
                                 settings.solver.divergence, scratch);
  return sph::solve_density(fluid, c.pairs(), c.factor, c.dt_s, c.rest_density_kg_m3,
                            settings.solver.density, scratch);
}

sim::CaseSettings cold(sim::CaseSettings settings) {
  settings.solver.divergence.warm_start_factor = 0;
  settings.solver.density.warm_start_factor = 0;
  return settings;
}

sim::CaseSettings cold_and_tight(const sim::CaseSettings& settings) {
  sim::CaseSettings tight = cold(settings);
  tight.solver.divergence.max_divergence_error_percent = kTightTolerancePercent;
  tight.solver.density.max_density_error_percent = kTightTolerancePercent;
  return tight;
}

CapturedStep capture_cold_impact(sim::Simulation& simulation) {
  while (simulation.step_count() < kImpactStep - 1) simulation.step();
  sim::Simulation impact(cold_and_tight(simulation.settings()), ParticleSet{});
  impact.restore_state(simulation.save_state());
  return capture_next_step(impact);
}

ConvergenceMetrics measure_convergence() {
  const sim::CaseSettings settings = load_shipped_case("convergence");
  sim::Simulation simulation(settings, ensemble_start(settings));
  ConvergenceMetrics m;
  m.impact_step = kImpactStep;
  m.tight_tolerance_percent = kTightTolerancePercent;
  m.divergence_tolerance_percent = settings.solver.divergence.max_divergence_error_percent;
  m.density_tolerance_percent = settings.solver.density.max_density_error_percent;
  const CapturedStep captured = capture_cold_impact(simulation);
  const sim::CaseSettings tight = cold_and_tight(settings);
  m.density = analyse(captured.density, tight, false, m.density_tolerance_percent);
  m.divergence = analyse(captured.divergence, tight, true, m.divergence_tolerance_percent);
  // The case's own impact step (warm-started), for the record.
  const sim::StepStats& warm = simulation.step();
  m.divergence_warm_initial_percent = warm.divergence.initial_error_percent;
  m.density_warm_initial_percent = warm.density.initial_error_percent;
  // The paper's frame: step 120 cold-started at the case's tolerances.
  while (simulation.step_count() < kPaperFrame - 1) simulation.step();
  sim::Simulation frame(cold(settings), ParticleSet{});
  frame.restore_state(simulation.save_state());
  const sim::StepStats& stats = frame.step();
  m.divergence_frame120 = stats.divergence;
  m.density_frame120 = stats.density;
  return m;
}

CaseResult run_convergence(const CaseOptions& options) {
  CaseResult r;
  r.name = "convergence";
  const ConvergenceMetrics m = measure_convergence();
  const std::string cite = " (docs/validation.md#convergence)";
  for (const auto& [name, s, tolerance, warm_initial, frame] :
       {std::tuple{"divergence", m.divergence, m.divergence_tolerance_percent,
                   m.divergence_warm_initial_percent, m.divergence_frame120},
        std::tuple{"density", m.density, m.density_tolerance_percent, m.density_warm_initial_percent,
                   m.density_frame120}}) {
    const std::string k = std::string(name) + ".";
    const sph::SolveReport& report = s.report;
    r.at_least(k + "initial_error_over_tolerance", report.initial_error_percent / tolerance, 10,
               "the cold-started impact step starts at least 10x above the paper's 0.01 %, so the "
               "figure shows convergence over a decade and more" + cite);
    r.at_least(k + "iterations_to_tight_tolerance", report.iterations, 30,
               "1e-8 % takes at least 30 iterations: the asymptotic contraction is measured after the "
               "compressed set has settled" + cite);
    r.at_most(k + "worst_error_ratio_per_iteration", worst_iteration_ratio(report), 1.0,
              "paper Fig. 4: the error falls in every iteration; catches a wrong factor, sign or "
              "over-relaxation" + cite);
    r.near(k + "asymptotic_contraction", s.measured_contraction, s.spectrum.spectral_radius(),
           s.contraction_band,
           "the spectral radius of I - omega D^-1 A on the particles still compressed at the end, from "
           "the assembled A of the same state (reference/jacobi_spectrum.h); band: the last ratio's "
           "change times theta / (1 - theta) or its two-step change times theta^2 / (1 - theta^2), the larger, theta the subdominant ratio, plus the Lanczos bound and "
           "1e-5 of round-off" + cite);
    // The band must resolve the rate 1 - rho: a solve whose ratios have not settled (the compressed
    // set still changing, a subdominant mode as slow as the dominant one) cannot confirm it.
    const double rate = 1 - s.spectrum.spectral_radius();  // <= 0: the matrix's iteration diverges
    r.at_most(k + "contraction_band_over_rate", rate > 0 ? s.contraction_band / rate : 1e300, 0.05,
              "the measured contraction resolves the predicted rate 1 - rho to 5 %: a 20x slower or a "
              "1.2x faster solve changes it by 95 % or 20 %" + cite);
    r.report(k + "final_error_percent", report.final_error_percent, "after the last iteration (1e-8 %)");
    r.report(k + "iterations_to_case_tolerance", s.iterations_to_case_tolerance,
             "first iteration at or below the case's 0.01 %");
    r.report(k + "compressed_particles_at_end", static_cast<double>(s.spectrum.active_particles),
             "the set the asymptotic iteration acts on");
    r.report(k + "smooth_mode_factor", s.spectrum.smooth_factor(), "1 - omega mu_min on that set");
    r.report(k + "oscillating_mode_factor", s.spectrum.oscillating_factor(), "1 - omega mu_max on that set");
    r.report(k + "subdominant_ratio", s.spectrum.subdominant_ratio(), "theta of the band");
    r.report(k + "warm_started_initial_error_percent", warm_initial,
             "the case's own impact step, with the warm start");
    r.report(k + "frame120.initial_error_percent", frame.initial_error_percent,
             "the paper's frame 120, cold-started at 0.01 %");
    r.report(k + "frame120.iterations", frame.iterations, "the paper's frame 120, cold-started at 0.01 %");
  }
  if (!options.report_dir.empty()) {
    std::string csv = "solve,iteration,error_percent\n";  // iteration 0: the error it starts from
    append_history(csv, "divergence", m.divergence.report);
    append_history(csv, "density", m.density.report);
    const std::string path = options.report_dir + "/convergence_impact.csv";
    io::write_file_atomically(path, csv);
    std::string prediction = "solve,predicted_contraction,measured_contraction,band,tight_tolerance_percent\n";
    for (const auto& [name, s] : {std::pair{"divergence", m.divergence}, std::pair{"density", m.density}}) {
      char line[160];
      std::snprintf(line, sizeof line, "%s,%.9g,%.9g,%.3g,%g\n", name, s.spectrum.spectral_radius(),
                    s.measured_contraction, s.contraction_band, m.tight_tolerance_percent);
      prediction += line;
    }
    io::write_file_atomically(options.report_dir + "/convergence_prediction.csv", prediction);
    std::string frame = "solve,iteration,error_percent\n";
    append_history(frame, "divergence", m.divergence_frame120);
    append_history(frame, "density", m.density_frame120);
    io::write_file_atomically(options.report_dir + "/convergence_step120.csv", frame);
    r.notes.push_back("per-iteration histories: " + path + " (impact), convergence_step120.csv (frame 120); "
                      "prediction: convergence_prediction.csv");
  }
  return r;
}

}  // namespace gsph::validation
