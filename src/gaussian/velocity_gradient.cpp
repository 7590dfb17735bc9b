#include "gaussian/velocity_gradient.h"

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

VelocityGradients compute_velocity_gradients(const ParticleSet& particles,
                                             const sph::NeighborList& fluid_neighbors,
                                             const sph::Kernel& kernel,
                                             const VelocityGradientSettings& settings) {
  const std::size_t n = particles.size();
  VelocityGradients out;
  out.gradient_1_s.assign(n, Mat3::Zero());
  std::vector<std::uint8_t> fell_back(n, 0);
  const bool corrected = settings.form == VelocityGradientForm::corrected;
#pragma omp parallel for schedule(static)
  for (std::size_t k = 0; k < n; ++k) {
    const Index i = static_cast<Index>(k);
    const GradientAndMoment gm = gradient_and_moment(particles, fluid_neighbors, kernel, i);
    if (!corrected) {
      out.gradient_1_s[k] = gm.plain_gradient_1_s;
      continue;
    }
    // G is symmetric in exact arithmetic (radial kernel); symmetrise away the round-off.
    const Mat3 g = 0.5 * (gm.moment + gm.moment.transpose());
    const Eigen::SelfAdjointEigenSolver<Mat3> eigen(g);
    const double smallest = eigen.eigenvalues().minCoeff();
    if (!(smallest >= settings.min_correction_eigenvalue)) {
      out.gradient_1_s[k] = gm.plain_gradient_1_s;
      fell_back[k] = 1;
      continue;
    }
    // L G^-1 through the eigendecomposition of G: G^-1 = Q diag(1/lambda) Q^T.
    const Mat3 g_inverse = eigen.eigenvectors() * eigen.eigenvalues().cwiseInverse().asDiagonal() *
                           eigen.eigenvectors().transpose();
    out.gradient_1_s[k] = gm.plain_gradient_1_s * g_inverse;
  }
  for (std::uint8_t f : fell_back) out.correction_fallbacks += f;
  return out;
}

}  // namespace gsph::gaussian
