#include "validation/covariance_lattice.h"

#include <random>
#include <unsupported/Eigen/MatrixFunctions>

#include "core/covariance.h"

namespace gsph::validation {

KinematicLattice make_kinematic_lattice(int per_axis, double support_in_spacings,
                                        const Mat3& velocity_gradient_1_s, unsigned seed) {
  KinematicLattice lattice;
  const double dx = 1.0 / 64;
  const double rest_density = 1000;  // docs/design.md#units
  lattice.spacing_m = dx;
  lattice.support_radius_m = support_in_spacings * dx;
  ParticleSet& p = lattice.particles;
  const std::size_t n = static_cast<std::size_t>(per_axis) * per_axis * per_axis;
  p.resize(n);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  std::uniform_real_distribution<double> scale(0.5 * dx, 2.0 * dx);
  const double centre = 0.5 * (per_axis - 1);
  // Points closer than h to a face miss part of their support; h = k dx excludes k layers.
  const int margin = static_cast<int>(std::ceil(support_in_spacings - 1e-12));
  std::size_t i = 0;
  for (int a = 0; a < per_axis; ++a)
    for (int b = 0; b < per_axis; ++b)
      for (int c = 0; c < per_axis; ++c, ++i) {
        p.position_m[i] = Vec3(a - centre, b - centre, c - centre) * dx;
        p.velocity_m_s[i] = velocity_gradient_1_s * p.position_m[i];
        p.mass_kg[i] = rest_density * dx * dx * dx;
        p.density_kg_m3[i] = rest_density;
        const Vec3 s(scale(rng), scale(rng), scale(rng));
        const Eigen::Quaterniond q(unit(rng), unit(rng), unit(rng), unit(rng) + 1.5);
        p.covariance_m2[i] = covariance_from_scale_rotation(s, q);
        auto inside = [&](int k) { return k >= margin && k < per_axis - margin; };
        if (inside(a) && inside(b) && inside(c)) lattice.interior.push_back(static_cast<Index>(i));
      }
  lattice.initial = p.covariance_m2;
  sph::update_neighbors(lattice.neighbors, p.position_m, nullptr, {}, lattice.support_radius_m);
  return lattice;
}

gaussian::CovarianceUpdateReport run_sph_updates(KinematicLattice& lattice, int steps, double dt_s,
                                                 const gaussian::CovarianceSettings& settings,
                                                 sph::KernelType kernel_type) {
  const sph::Kernel kernel(kernel_type, lattice.support_radius_m);
  gaussian::CovarianceUpdateReport last;
  for (int s = 0; s < steps; ++s)
    last = gaussian::update_covariances(lattice.particles, lattice.neighbors, kernel, dt_s, settings);
  return last;
}

void run_analytic_updates(ParticleSet& particles, const Mat3& velocity_gradient_1_s, int steps,
                          double dt_s, const gaussian::CovarianceSettings& settings) {
  const std::vector<Mat3> gradients(particles.size(), velocity_gradient_1_s);
  for (int s = 0; s < steps; ++s)
    gaussian::update_covariances_with_gradients(particles, gradients, dt_s, settings);
}

double max_relative_error(const std::vector<Mat3>& covariances, const std::vector<Mat3>& initial,
                          const Mat3& deformation, const std::vector<Index>& which) {
  double worst = 0;
  auto error_of = [&](std::size_t i) {
    const Mat3 exact = deformation * initial[i] * deformation.transpose();
    worst = std::max(worst, (covariances[i] - exact).norm() / exact.norm());
  };
  if (which.empty())
    for (std::size_t i = 0; i < covariances.size(); ++i) error_of(i);
  else
    for (Index i : which) error_of(i);
  return worst;
}

Mat3 exact_deformation(const Mat3& velocity_gradient_1_s, double t_s) {
  return Mat3((velocity_gradient_1_s * t_s).exp());
}

}  // namespace gsph::validation
