#include "gaussian/velocity_gradient.h"

#include <Eigen/Eigenvalues>

#include "gaussian/pair_gradient_sum.h"

namespace gsph::gaussian {

GradientAndMoment gradient_and_moment(const ParticleSet& particles,
                                      const sph::NeighborList& fluid_neighbors,
                                      const sph::Kernel& kernel, Index i) {
  GradientAndMoment out;
  const Vec3& x_i = particles.position_m[i];
  const Vec3& v_i = particles.velocity_m_s[i];
  sph::for_each_neighbor(i, fluid_neighbors, [&](Index j) {
    const Vec3 grad_w = kernel.gradient(x_i - particles.position_m[j]);
    const double volume_j = particles.mass_kg[j] / particles.density_kg_m3[j];
    out.plain_gradient_1_s += volume_j * (particles.velocity_m_s[j] - v_i) * grad_w.transpose();
    out.moment += volume_j * (particles.position_m[j] - x_i) * grad_w.transpose();
  });
  return out;
}

GradientAndMoment gradient_and_moment_from_pairs(const ParticleSet& particles,
                                                 std::span<const double> volumes_m3,
                                                 const sph::NeighborList& fluid_neighbors,
                                                 std::span<const sph::PairGradient> fluid_grad_w,
                                                 Index i, bool with_moment) {
  GradientAndMoment out;
  out.plain_gradient_1_s = weighted_difference_gradient(particles.velocity_m_s, volumes_m3,
                                                        fluid_neighbors, fluid_grad_w, i);
  if (with_moment)
    out.moment = weighted_difference_gradient(particles.position_m, volumes_m3, fluid_neighbors,
                                              fluid_grad_w, i);
  return out;
}

void particle_volumes(const ParticleSet& particles, std::vector<double>& volumes_m3) {
  const std::size_t n = particles.size();
  volumes_m3.resize(n);
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) volumes_m3[i] = particles.mass_kg[i] / particles.density_kg_m3[i];
}

ParticleVelocityGradient velocity_gradient_of(const GradientAndMoment& sums,
                                              const VelocityGradientSettings& settings) {
  if (settings.form != VelocityGradientForm::corrected) return {sums.plain_gradient_1_s, false};
  // G is symmetric in exact arithmetic (radial kernel); symmetrise away the round-off.
  const Mat3 g = 0.5 * (sums.moment + sums.moment.transpose());
  const Eigen::SelfAdjointEigenSolver<Mat3> eigen(g);
  const double smallest = eigen.eigenvalues().minCoeff();
  if (!(smallest >= settings.min_correction_eigenvalue)) return {sums.plain_gradient_1_s, true};
  // L G^-1 through the eigendecomposition of G: G^-1 = Q diag(1/lambda) Q^T.
  const Mat3 g_inverse = eigen.eigenvectors() * eigen.eigenvalues().cwiseInverse().asDiagonal() *
                         eigen.eigenvectors().transpose();
  return {sums.plain_gradient_1_s * g_inverse, false};
}

VelocityGradients compute_velocity_gradients(const ParticleSet& particles,
                                             const sph::NeighborList& fluid_neighbors,
                                             const sph::Kernel& kernel,
                                             const VelocityGradientSettings& settings) {
  const std::size_t n = particles.size();
  VelocityGradients out;
  out.gradient_1_s.assign(n, Mat3::Zero());
  std::vector<std::uint8_t> fell_back(n, 0);
#pragma omp parallel for schedule(static)
  for (std::size_t k = 0; k < n; ++k) {
    const ParticleVelocityGradient l = velocity_gradient_of(
        gradient_and_moment(particles, fluid_neighbors, kernel, static_cast<Index>(k)), settings);
    out.gradient_1_s[k] = l.gradient_1_s;
    fell_back[k] = l.fell_back ? 1 : 0;
  }
  for (std::uint8_t f : fell_back) out.correction_fallbacks += f;
  return out;
}

}  // namespace gsph::gaussian
