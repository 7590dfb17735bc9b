#include "io/particle_fields.h"

#include <Eigen/Eigenvalues>

namespace gsph::io {

PrincipalAxes principal_axes(const Mat3& covariance) {
  const Eigen::SelfAdjointEigenSolver<Mat3> eigen(covariance);
  const Vec3 root = eigen.eigenvalues().cwiseMax(0.0).cwiseSqrt();
  PrincipalAxes result;
  result.sqrt_covariance = eigen.eigenvectors() * root.asDiagonal() * eigen.eigenvectors().transpose();
  for (int k = 0; k < 3; ++k) result.axes[k] = eigen.eigenvectors().col(k) * root[k];
  return result;
}

double density_error(double density_kg_m3, double rest_density_kg_m3) {
  return (density_kg_m3 - rest_density_kg_m3) / rest_density_kg_m3;
}

Vec3 base_colour(const ParticleSet& particles, std::size_t i) {
  constexpr double c0 = 0.28209479177387814;  // Y_0^0 = 1/(2 sqrt(pi)), the 3DGS SH_C0
  const std::size_t block = 3 * static_cast<std::size_t>(particles.sh_coefficients_per_channel());
  if (particles.sh_coefficients.size() < (i + 1) * block) return Vec3::Constant(0.5);
  const float* dc = particles.sh_coefficients.data() + i * block;
  return Vec3(0.5 + c0 * dc[0], 0.5 + c0 * dc[1], 0.5 + c0 * dc[2]).cwiseMax(0.0);
}

}  // namespace gsph::io
