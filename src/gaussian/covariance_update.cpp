#include "gaussian/covariance_update.h"

#include <unsupported/Eigen/MatrixFunctions>

#include "core/errors.h"

namespace gsph::gaussian {

namespace {

// Inverts m (times rhs) unless its reciprocal condition number is below the threshold.
std::optional<Mat3> solve_unless_singular(const Mat3& m, const Mat3& rhs, double singular_rcond) {
  const Eigen::PartialPivLU<Mat3> lu(m);
  const double rcond = lu.rcond();
  if (!(rcond >= singular_rcond)) return std::nullopt;
  return Mat3(lu.solve(rhs));
}

}  // namespace

std::optional<Mat3> covariance_step_matrix(const Mat3& velocity_gradient_1_s, double dt_s,
                                           CovarianceIntegrator integrator, double singular_rcond) {
  const Mat3 dt_l = dt_s * velocity_gradient_1_s;
  const Mat3 identity = Mat3::Identity();
  switch (integrator) {
    case CovarianceIntegrator::implicit_euler:
      // Paper, "Covariance update": Sigma' = (I - dt grad v)^-1 Sigma (I - dt grad v^T)^-1.
      return solve_unless_singular(identity - dt_l, identity, singular_rcond);
    case CovarianceIntegrator::exponential:
      // dF/dt = L F with L constant over the step: F(dt) = exp(dt L) F(0).
      return Mat3(dt_l.exp());
    case CovarianceIntegrator::cayley:
      // Implicit midpoint for dF/dt = L F: (I - dt L/2) F' = (I + dt L/2) F.
      return solve_unless_singular(identity - 0.5 * dt_l, identity + 0.5 * dt_l, singular_rcond);
  }
  return std::nullopt;
}

CovarianceUpdateReport update_covariances_with_gradients(ParticleSet& particles,
                                                         const std::vector<Mat3>& gradients_1_s,
                                                         double dt_s,
                                                         const CovarianceSettings& settings) {
  const std::size_t n = particles.size();
  GSPH_CHECK(gradients_1_s.size() == n, "one velocity gradient per particle");
  CovarianceUpdateReport report;
  if (!settings.enabled) return report;
  if (settings.track_deformation && particles.deformation.empty())
    particles.deformation.assign(n, Mat3::Identity());
  const bool track = !particles.deformation.empty();
  std::vector<std::uint8_t> singular(n, 0);
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    const std::optional<Mat3> a =
        covariance_step_matrix(gradients_1_s[i], dt_s, settings.integrator, settings.singular_rcond);
    if (!a) {
      singular[i] = 1;
      continue;
    }
    // A Sigma A^T is symmetric positive definite for SPD Sigma and non-singular A; symmetrise
    // so that round-off never makes the stored matrix asymmetric.
    const Mat3 updated = *a * particles.covariance_m2[i] * a->transpose();
    particles.covariance_m2[i] = 0.5 * (updated + updated.transpose());
    if (track) particles.deformation[i] = *a * particles.deformation[i];
  }
  for (std::size_t i = 0; i < n; ++i) {
    if (singular[i]) {
      ++report.singular;
      if (!report.first_singular_particle) report.first_singular_particle = static_cast<Index>(i);
    } else {
      ++report.updated;
    }
    report.max_gradient_norm_1_s = std::max(report.max_gradient_norm_1_s, gradients_1_s[i].norm());
  }
  return report;
}

CovarianceUpdateReport update_covariances(ParticleSet& particles, const sph::Neighborhood& neighbors,
                                          const sph::Kernel& kernel, double dt_s,
                                          const CovarianceSettings& settings) {
  if (!settings.enabled) return {};
  const VelocityGradients gradients =
      compute_velocity_gradients(particles, neighbors.fluid, kernel, settings.gradient);
  CovarianceUpdateReport report =
      update_covariances_with_gradients(particles, gradients.gradient_1_s, dt_s, settings);
  report.correction_fallbacks = gradients.correction_fallbacks;
  return report;
}

}  // namespace gsph::gaussian
