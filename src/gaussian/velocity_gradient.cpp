#include "gaussian/velocity_gradient.h"

#include <Eigen/Eigenvalues>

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

namespace {

// sum_k V_j (a_j - a_i) (x) grad_i W_ij over particle i's pairs, in nine scalar sums: written as an
// Eigen outer-product add, the loop was not inlined and took most of the covariance update.
template <class Field>
Mat3 weighted_difference_gradient(const Field& field, std::span<const double> volumes_m3,
                                  const sph::NeighborList& fluid_neighbors,
                                  std::span<const sph::PairGradient> fluid_grad_w, Index i) {
  const Vec3& a_i = field[i];
  double s00 = 0, s01 = 0, s02 = 0, s10 = 0, s11 = 0, s12 = 0, s20 = 0, s21 = 0, s22 = 0;
  const Index end = fluid_neighbors.offsets[i + 1];
  for (Index k = fluid_neighbors.offsets[i]; k < end; ++k) {
    const Index j = fluid_neighbors.indices[k];
    // Read from the stored table, so the single-precision rounding cannot be folded away.
    const float* g = fluid_grad_w[k].data();
    const double g0 = g[0], g1 = g[1], g2 = g[2];
    const double volume_j = volumes_m3[j];
    const double d0 = volume_j * (field[j][0] - a_i[0]);
    const double d1 = volume_j * (field[j][1] - a_i[1]);
    const double d2 = volume_j * (field[j][2] - a_i[2]);
    s00 += d0 * g0, s01 += d0 * g1, s02 += d0 * g2;
    s10 += d1 * g0, s11 += d1 * g1, s12 += d1 * g2;
    s20 += d2 * g0, s21 += d2 * g1, s22 += d2 * g2;
  }
  Mat3 sum;
  sum << s00, s01, s02, s10, s11, s12, s20, s21, s22;
  return sum;
}

}  // namespace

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
