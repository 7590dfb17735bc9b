// The DFSPH pressure systems rebuilt from the particle state alone, as an independent reference
// for the solver: its own cubic-spline kernel (written out here, not sph/kernels.h), its own
// neighbour search (a hash of cells of the support radius), its own Akinci boundary volumes, its
// own summation densities, density rates and assembly of G and A = D G (the formulas of
// density_system.h). It shares with the solver only the particle state and the linear algebra.
// The walls' pressure term carries q_i once (BoundaryPressure::own, Akinci 2012 Eq. 10) or, with
// the mirrored wall pressure, boundary_pressure_factor = 2 times (p_b = p_i, Adami, Hu & Adams 2012
// Eq. 27; its hydrostatic part is in v*): then G_ii changes, D does not, and A = D G is not
// symmetric.
#pragma once
#include <span>
#include <vector>

#include "reference/direct_solve.h"

namespace gsph::reference {

struct IndependentInput {
  std::span<const Vec3> position_m;
  std::span<const Vec3> velocity_m_s;
  std::span<const double> mass_kg;
  std::span<const Vec3> boundary_position_m;  // Akinci 2012 boundary particles; may be empty
  double rest_density_kg_m3 = 1000;
  double support_radius_m = 0;  // h of the cubic spline
  double boundary_pressure_factor = 1;  // 1: the walls' own term; 2: mirrored
};

struct IndependentSystem {
  DensitySystem system;               // G, A, diagonal from the system's own pairs
  Vector density_kg_m3;               // sum_j m_j W_ij (self included) + sum_b rho0 Psi_b W_ib
  Vector density_rate_kg_m3_s;        // (D v)_i of the input velocities
  Vector density_rate_magnitude;      // sum of |terms| of (D v)_i: the scale of its round-off
  std::vector<double> boundary_volume_m3;  // Psi_b = 1 / sum_k W_bk over boundary particles
  std::size_t fluid_pairs = 0;        // ordered pairs i != j within h
  std::vector<int> neighbour_count;   // fluid j != i and boundary particles within h, per particle
};

IndependentSystem build_independent_system(const IndependentInput& input);

// The cubic spline in the support-radius form (Monaghan 1992; sigma = 8 / (pi h^3)): W and
// (dW/dr) / r at distance r.
double cubic_spline_value(double r_m, double h_m);
double cubic_spline_gradient_over_r(double r_m, double h_m);

}  // namespace gsph::reference
