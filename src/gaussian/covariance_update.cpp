#include "gaussian/covariance_update.h"

#include <cmath>
#include <limits>

#include <unsupported/Eigen/MatrixFunctions>

#include "core/errors.h"
#include "gaussian/pair_gradient_sum.h"
#include "gaussian/small_matrix.h"

namespace gsph::gaussian {

namespace {

// (m^-1 rhs) by the closed-form 3x3 inverse unless the reciprocal condition number
// 1 / (|m|_1 |m^-1|_1) is below the threshold (NaN and inf of a zero determinant count as below).
// rhs null stands for the identity.
// Inlined into the per-Gaussian loop: returned through memory, the matrix cost a store-forward stall.
[[gnu::always_inline]] inline std::optional<Mat3> solve_unless_singular(const Mat3& m,
                                                                         const Mat3* rhs,
                                                                         double singular_rcond) {
  const Mat3 inverse = inverse_by_cofactors(m);
  // rcond >= threshold, without a second division; false for NaN.
  if (!(singular_rcond * (one_norm(m) * one_norm(inverse)) <= 1.0)) return std::nullopt;
  if (rhs == nullptr) return inverse;
  return Mat3(inverse * *rhs);
}

// Paper, "Covariance update": Sigma' = (I - dt grad v)^-1 Sigma (I - dt grad v^T)^-1.
[[gnu::always_inline]] inline std::optional<Mat3> implicit_euler_step(const Mat3& l, double dt_s,
                                                                      double singular_rcond) {
  return solve_unless_singular(Mat3::Identity() - dt_s * l, nullptr, singular_rcond);
}

// The paper's integrator inlined into the per-Gaussian loop, the others through the call.
[[gnu::always_inline]] inline std::optional<Mat3> step_matrix(const Mat3& l, double dt_s, CovarianceIntegrator integrator,
                                double singular_rcond) {
  if (integrator == CovarianceIntegrator::implicit_euler)
    return implicit_euler_step(l, dt_s, singular_rcond);
  return covariance_step_matrix(l, dt_s, integrator, singular_rcond);
}

}  // namespace

std::optional<Mat3> covariance_step_matrix(const Mat3& velocity_gradient_1_s, double dt_s,
                                           CovarianceIntegrator integrator, double singular_rcond) {
  const Mat3 dt_l = dt_s * velocity_gradient_1_s;
  const Mat3 identity = Mat3::Identity();
  switch (integrator) {
    case CovarianceIntegrator::implicit_euler:
      return implicit_euler_step(velocity_gradient_1_s, dt_s, singular_rcond);
    case CovarianceIntegrator::exponential:
      // dF/dt = L F with L constant over the step: F(dt) = exp(dt L) F(0).
      return Mat3(dt_l.exp());
    case CovarianceIntegrator::cayley:
      // Implicit midpoint for dF/dt = L F: (I - dt L/2) F' = (I + dt L/2) F.
    {
      const Mat3 rhs = identity + 0.5 * dt_l;
      return solve_unless_singular(identity - 0.5 * dt_l, &rhs, singular_rcond);
    }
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
        step_matrix(gradients_1_s[i], dt_s, settings.integrator, settings.singular_rcond);
    if (!a) {
      singular[i] = 1;
      continue;
    }
    particles.covariance_m2[i] = symmetric_congruence(*a, particles.covariance_m2[i]);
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

CovarianceUpdateReport advance_covariances(ParticleSet& particles,
                                           const sph::NeighborList& fluid_neighbors,
                                           std::span<const sph::PairGradient> fluid_grad_w,
                                           double support_radius_m, double dt_s,
                                           const CovarianceSettings& settings) {
  if (!settings.enabled) return {};
  const std::size_t n = particles.size();
  GSPH_CHECK(fluid_neighbors.query_count() == n && fluid_grad_w.size() == fluid_neighbors.indices.size(),
             "the pair gradients of the fluid lists of these particles");
  if (settings.track_deformation && particles.deformation.empty())
    particles.deformation.assign(n, Mat3::Identity());
  const bool track = !particles.deformation.empty();
  const bool corrected = settings.gradient.form == VelocityGradientForm::corrected;
  const CovarianceStretchLimit& limit = settings.stretch_limit;
  const double axis_limit_m = limit.max_axis_over_support_radius * support_radius_m;
  std::vector<double> volumes_m3;
  particle_volumes(particles, volumes_m3);
  std::size_t updated = 0, fallbacks = 0, singular = 0, limited = 0;
  Index first_singular = std::numeric_limits<Index>::max();
  double max_squared_norm = 0;  // one square root at the end: max sqrt = sqrt max
  // Counts, min and max are exact in any order: the report is the same for any thread count.
#pragma omp parallel for schedule(static) \
    reduction(+ : updated, fallbacks, singular, limited) reduction(min : first_singular) \
    reduction(max : max_squared_norm)
  for (std::size_t k = 0; k < n; ++k) {
    const Index i = static_cast<Index>(k);
    ParticleVelocityGradient l;
    if (corrected)
      l = velocity_gradient_of(gradient_and_moment_from_pairs(particles, volumes_m3, fluid_neighbors,
                                                              fluid_grad_w, i, true),
                               settings.gradient);
    else
      l.gradient_1_s = weighted_difference_gradient(particles.velocity_m_s, volumes_m3,
                                                    fluid_neighbors, fluid_grad_w, i);
    if (l.fell_back) ++fallbacks;
    max_squared_norm = std::max(max_squared_norm, l.gradient_1_s.squaredNorm());
    const std::optional<Mat3> a =
        step_matrix(l.gradient_1_s, dt_s, settings.integrator, settings.singular_rcond);
    if (!a) {
      ++singular;
      first_singular = std::min(first_singular, i);
      continue;
    }
    ++updated;
    Mat3& sigma = particles.covariance_m2[k];
    const Mat3 before = sigma;
    sigma = symmetric_congruence(*a, before);
    if (limit.enabled && limit_stretch(sigma, before, axis_limit_m, limit)) ++limited;
    if (track) particles.deformation[k] = *a * particles.deformation[k];
  }
  CovarianceUpdateReport report;
  report.updated = updated;
  report.correction_fallbacks = fallbacks;
  report.singular = singular;
  if (singular > 0) report.first_singular_particle = first_singular;
  report.max_gradient_norm_1_s = std::sqrt(max_squared_norm);
  report.stretch_limited = limited;
  return report;
}

}  // namespace gsph::gaussian
