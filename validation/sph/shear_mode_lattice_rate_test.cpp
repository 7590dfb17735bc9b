// The independent lattice sum of the viscous shear-mode rate
// (src/validation/shear_mode_lattice_rate.h) against its closed-form continuum limit nu k^2 and a
// sum by hand, and the explicit Euler rate.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "validation/shear_mode_lattice_rate.h"

namespace gsph::validation {
namespace {

ShearModeLattice long_wave(double support_in_spacings, double regularisation_over_h2) {
  ShearModeLattice s;
  s.particle_radius_m = 0.005;
  s.support_radius_m = support_in_spacings * 2 * s.particle_radius_m;
  s.kinematic_viscosity_m2_s = 1e-2;
  s.wavenumber_1_m = 2 * std::numbers::pi / (1000 * 2 * s.particle_radius_m);  // k h <= 0.05
  s.regularisation_over_h2 = regularisation_over_h2;
  return s;
}

// With eps = 0 the continuum sum is nu k^2 (1 - O((k h)^2 / 12)): 2(d+2) times the moment
// integral of x^2 z^2 |W'| / r^3, which is 1/5 (4 pi / 15 from the angles, 3 / (4 pi) from
// integrating r^3 |W'| by parts). At h = 8 spacings the mode adds at most (k h)^2 / 12 = 2.1e-4
// and the lattice sums differ from the integral by -4.1e-4 (cubic spline) and -7.1e-4 (Wendland
// C2), measured; a wrong 2(d+2) or moment would be off by O(1).
TEST(ShearModeLatticeRate, ContinuumLimitIsNuKSquared) {
  for (sph::KernelType kernel : {sph::KernelType::cubic_spline, sph::KernelType::wendland_c2}) {
    ShearModeLattice s = long_wave(8, 0);
    s.kernel = kernel;
    const double k = s.wavenumber_1_m;
    EXPECT_NEAR(shear_mode_lattice_rate_1_s(s) / (s.kinematic_viscosity_m2_s * k * k), 1.0, 1e-3)
        << sph::kernel_name(kernel);
  }
}

// The project's lattice (h = 2 spacings, 26 neighbours) has a coarser sum: 0.711 of nu k^2 with
// eps = 0 for the cubic spline (hand sum over the 4 xz diagonals and 8 corners: 0.1423 / 0.2).
TEST(ShearModeLatticeRate, ProjectLatticeSumByHand) {
  const ShearModeLattice s = long_wave(2, 0);
  const double k = s.wavenumber_1_m;
  // a^3 x^2 z^2 |W'| / r^3 = 3 (1 - q)^2 / (pi (r/a)^3) (|W'| h^4 = 48 (1 - q)^2 / pi, h = 2a) at
  // the 4 xz diagonals (q = 0.707) and the 8 corners (q = 0.866); the other neighbours have
  // x z = 0. Over S a^3 = sum W a^3 = 1 - 2.75e-5 (kernel_moments), with 1 - cos -> k^2 z^2 / 2.
  const double q2 = std::sqrt(2.0) / 2, q3 = std::sqrt(3.0) / 2;
  const double pi = std::numbers::pi;
  const double diagonals = 4 * 3 * (1 - q2) * (1 - q2) / (pi * std::pow(std::sqrt(2.0), 3));
  const double corners = 8 * 3 * (1 - q3) * (1 - q3) / (pi * std::pow(std::sqrt(3.0), 3));
  const double lattice_density_sum = 1 - 2.7534e-5;
  const double by_hand = 10 * (diagonals + corners) / 2 / lattice_density_sum;
  EXPECT_NEAR(shear_mode_lattice_rate_1_s(s) / (s.kinematic_viscosity_m2_s * k * k), by_hand, 1e-5);
}

TEST(ShearModeLatticeRate, ExplicitEulerRate) {
  EXPECT_NEAR(explicit_euler_decay_rate_1_s(10.0, 0.01), -std::log(0.9) / 0.01, 1e-12);
}

}  // namespace
}  // namespace gsph::validation
