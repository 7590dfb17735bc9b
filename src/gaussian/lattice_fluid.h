// The fluid's lattice (docs/design.md#lattice): particle radius r, spacing 2r, kernel support
// h = factor r, mass rho0 (2r)^3, written once here; the filling seeds,
// the relaxation and the simulation take their constants from it (the relaxation rounds the mass
// as pow does, see gaussian/initial_relaxation.cpp).
#pragma once
#include "sph/kernels.h"

namespace gsph::gaussian {

struct LatticeFluid {
  double particle_radius_m = 0.005;  // the paper's r
  double rest_density_kg_m3 = 1000;  // water
  sph::KernelType kernel = sph::KernelType::cubic_spline;
  double support_radius_factor = 4;  // h / r

  double spacing_m() const { return 2 * particle_radius_m; }
  double support_radius_m() const { return support_radius_factor * particle_radius_m; }
  // rho0 (2r)^3: a lattice of spacing 2r then starts at rho = rho0 (to the lattice sum, -2.8e-5
  // for the cubic spline at h = 4r). SPlisHSPlasH uses 0.8 (2r)^3, which starts a column at 0.8 rho0.
  double particle_mass_kg() const {
    const double spacing = spacing_m();
    return rest_density_kg_m3 * spacing * spacing * spacing;
  }
  sph::Kernel make_kernel() const { return sph::Kernel(kernel, support_radius_m()); }
};

}  // namespace gsph::gaussian
