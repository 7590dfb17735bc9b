#include "validation/covariance_dynamic.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "gaussian/covariance_update.h"
#include "gaussian/velocity_gradient.h"
#include "io/atomic_file.h"
#include "sim/simulation.h"
#include "validation/ensemble.h"
#include "validation/small_dam_break.h"

namespace gsph::validation {

namespace {

using gaussian::CovarianceIntegrator;

// The small dam break for 0.5 s, without the run's own covariance hook.
sim::CaseSettings dam_break() {
  sim::CaseSettings s = small_dam_break_case();
  s.description = "covariance_dynamic: small dam break driving the covariance update";
  s.time.end_time_s = 0.5;
  s.covariance.enabled = false;  // this case runs the three integrators itself, below
  return s;
}

// det Sigma in extended precision (x87 long double, eps 5.4e-20). In double, the cofactor sums of
// a Sigma with cond ~1e7 cancel: that evaluation error reached 36x the update's round-off bound,
// and 0.07x in extended precision (docs/validation.md#covariance_dynamic).
long double extended_determinant(const Mat3& a) { return a.cast<long double>().determinant(); }

double quantile(std::vector<double> values, double q) {
  std::sort(values.begin(), values.end());
  const std::size_t k = static_cast<std::size_t>(q * (values.size() - 1) + 0.5);
  return values[k];
}

}  // namespace

CaseResult run_covariance_dynamic(const CaseOptions& options) {
  CaseResult r;
  r.name = "covariance_dynamic";
  const sim::CaseSettings settings = dam_break();
  sim::Simulation simulation(settings, ensemble_start(settings));
  simulation.spatial_reorder_interval_steps = 0;  // the copies below are indexed like the fluid
  const std::size_t n = simulation.fluid().size();
  const CovarianceIntegrator integrators[3] = {CovarianceIntegrator::implicit_euler,
                                               CovarianceIntegrator::exponential,
                                               CovarianceIntegrator::cayley};
  const char* names[3] = {"implicit_euler", "exponential", "cayley"};
  // One covariance copy per integrator, all driven by the same gradients (Sigma does not feed back
  // into the dynamics). With reordering off, index i stays particle i.
  ParticleSet copies[3];
  for (ParticleSet& c : copies) {
    c.resize(n);
    c.covariance_m2 = simulation.fluid().covariance_m2;
  }
  const std::vector<Mat3> initial = simulation.fluid().covariance_m2;
  std::size_t singular[3] = {0, 0, 0};
  // log(det Sigma_N / det Sigma_0) each integrator must give, summed from the gradients alone:
  // det(B Sigma B^T) = det(B)^2 det(Sigma) with B its step matrix.
  std::vector<double> expected_log_det[3];
  for (auto& e : expected_log_det) e.assign(n, 0.0);
  // Sum over the steps of cond(Sigma_i) = lambda_max / lambda_min: the round-off of log det Sigma
  // after one update is at most about 30 eps cond(Sigma) (docs/validation.md#covariance_dynamic).
  std::vector<double> summed_condition[3];
  for (auto& c : summed_condition) c.assign(n, 0.0);
  simulation.post_step_hooks.push_back([&](const sim::PostStepContext& context) {
    const gaussian::VelocityGradients g = gaussian::compute_velocity_gradients(
        context.fluid, context.neighbors.fluid, context.kernel, {});
    const double dt = context.dt_s;
    for (std::size_t i = 0; i < n; ++i) {
      const Mat3& L = g.gradient_1_s[i];
      const Mat3 I = Mat3::Identity();
      expected_log_det[0][i] -= 2 * std::log(std::abs((I - dt * L).determinant()));  // (I - dt L)^-1
      expected_log_det[1][i] += 2 * dt * L.trace();  // det exp(dt L) = exp(dt tr L)
      expected_log_det[2][i] += 2 * std::log(std::abs((I + 0.5 * dt * L).determinant() /
                                                      (I - 0.5 * dt * L).determinant()));
    }
    for (int k = 0; k < 3; ++k) {
      gaussian::CovarianceSettings settings;
      settings.integrator = integrators[k];
      singular[k] += gaussian::update_covariances_with_gradients(copies[k], g.gradient_1_s,
                                                                 context.dt_s, settings).singular;
      for (std::size_t i = 0; i < n; ++i) {
        const Vec3 lambda =
            Eigen::SelfAdjointEigenSolver<Mat3>(copies[k].covariance_m2[i], Eigen::EigenvaluesOnly)
                .eigenvalues();
        summed_condition[k][i] += lambda.maxCoeff() / lambda.minCoeff();
      }
    }
  });
  while (simulation.time_s() < simulation.settings().time.end_time_s) simulation.step();
  r.report("steps", static_cast<double>(simulation.step_count()), "CFL steps to t = 0.5 s");
  std::vector<double> ratios[3];
  for (int k = 0; k < 3; ++k) {
    double min_eigenvalue_ratio = 1e300, worst_log_det_error = 0;
    for (std::size_t i = 0; i < n; ++i) {
      const Mat3& s = copies[k].covariance_m2[i];
      const long double det_ratio = extended_determinant(s) / extended_determinant(initial[i]);
      ratios[k].push_back(double(det_ratio));
      const double round_off = std::numeric_limits<double>::epsilon() * summed_condition[k][i];
      worst_log_det_error = std::max(
          worst_log_det_error, std::abs(double(std::log(det_ratio)) - expected_log_det[k][i]) / round_off);
      const double lambda_min = Eigen::SelfAdjointEigenSolver<Mat3>(s).eigenvalues().minCoeff();
      min_eigenvalue_ratio = std::min(min_eigenvalue_ratio, lambda_min / initial[i].trace());
    }
    const std::string key = names[k];
    r.at_most(key + ".max_log_det_error_over_round_off", worst_log_det_error, 30,
              "det Sigma_N / det Sigma_0 = prod det(B_k)^2 of the integrator's step matrix B_k, "
              "summed from the gradients alone, to 30 eps sum_k cond(Sigma_k); catches a wrong "
              "sign or factor of dt, or B applied on one side (docs/validation.md#covariance_dynamic)");
    r.report(key + ".min_eigenvalue_over_trace_sigma0", min_eigenvalue_ratio,
             "smallest eigenvalue of Sigma over tr Sigma0 (positive by construction: B Sigma B^T)");
    r.report(key + ".singular_steps", static_cast<double>(singular[k]), "(I - dt L) singular: kept Sigma");
    for (auto [label, q] : {std::pair{"min", 0.0}, std::pair{"p05", 0.05}, std::pair{"median", 0.5},
                            std::pair{"p95", 0.95}, std::pair{"max", 1.0}})
      r.report(key + ".det_ratio_" + label, quantile(ratios[k], q), "det Sigma / det Sigma0 at t = 0.5 s");
  }
  if (!options.report_dir.empty()) {
    write_metrics_csv(r, options.report_dir + "/covariance_dynamic.csv");
    std::ostringstream csv;
    csv << "particle,implicit_euler,exponential,cayley\n";
    csv.precision(17);
    for (std::size_t i = 0; i < n; ++i)
      csv << i << "," << ratios[0][i] << "," << ratios[1][i] << "," << ratios[2][i] << "\n";
    io::write_file_atomically(options.report_dir + "/covariance_dynamic_det_ratio.csv", csv.str());
  }
  return r;
}

}  // namespace gsph::validation
