// The decay rate that the SPH viscosity of sph/forces.h gives the shear mode v = U cos(k z) e_x on
// the fluid lattice, and a bound on how far a block's faces shift it, by lattice sums with this
// file's own kernel (independent of sph::Kernel, the neighbour search and the pair tables).
#pragma once
#include <array>

#include "sph/kernels.h"

namespace gsph::validation {

struct ShearModeLattice {
  sph::KernelType kernel = sph::KernelType::cubic_spline;
  double support_radius_m = 0.02;
  double particle_radius_m = 0.005;  // simple cubic lattice of spacing 2r
  double kinematic_viscosity_m2_s = 1e-2;
  double wavenumber_1_m = 1;
  double regularisation_over_h2 = 0.01;  // the 0.01 h^2 of sph/forces.h
};

// On the infinite lattice the viscous acceleration of sph/forces.h is a_i = -lambda v_i (the
// sin(k z_i) part of v_ij cancels between the neighbours at +-z_ij), with
//   lambda = 2(d+2) nu / S sum_j (1 - cos(k z_ij)) x_ij^2 |W'(r_ij)| / (r_ij (r_ij^2 + eps h^2)),
// S = sum_j W(|x_ij|) including j = i (m_j / rho_ij = 1 / S on the lattice), d = 3. In 1/s;
// its continuum limit (h / 2r -> infinity, eps -> 0, k h -> 0) is nu k^2.
double shear_mode_lattice_rate_1_s(const ShearModeLattice& lattice);

// A block of counts[0] x counts[1] x counts[2] lattice points with the mode
// c_i = cos(k (z_i - z_0)), z_0 half a spacing below the lowest layer. Near the faces the operator L of sph/forces.h (with
// rho_i = m sum_{j in block} W_ij) differs from lambda; L is symmetric, so by first-order
// perturbation theory the faces shift the mode's rate by <c, L c - lambda c> / <c, c>. Returns the
// bound sum_i |c_i| |(L c)_i - lambda c_i| / (lambda sum_i c_i^2) on that relative shift.
double shear_mode_face_shift_bound(const ShearModeLattice& lattice,
                                   const std::array<int, 3>& counts);

// The rate at which explicit Euler, v_{n+1} = (1 - lambda dt) v_n, lets the amplitude decay:
// -ln(1 - lambda dt) / dt.
double explicit_euler_decay_rate_1_s(double rate_1_s, double dt_s);

}  // namespace gsph::validation
