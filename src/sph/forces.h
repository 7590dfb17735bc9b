// Non-pressure accelerations of the fluid: gravity, viscosity as an explicit SPH Laplacian of the
// velocity with a kinematic viscosity, and optional XSPH velocity smoothing.
#pragma once
#include <span>
#include <vector>

#include "core/particle_set.h"
#include "sph/pair_kernels.h"

namespace gsph::sph {

// a_i = g + 2 (d + 2) nu sum_j m_j / rho_ij (v_ij . x_ij) / (|x_ij|^2 + 0.01 h^2) gradW_ij, d = 3
// (the 2(d+2) Laplacian form of Monaghan 2005, "Smoothed particle hydrodynamics", Rep. Prog.
// Phys. 68:1703, also SPlisHSPlasH's "Standard" viscosity), with
// rho_ij = (rho_i + rho_j)/2 so that the pair forces m_i a_i are antisymmetric (momentum-conserving).
// Boundary particles exert no viscous force (free slip). Writes accel[i] (resized to n).
void compute_non_pressure_accelerations(const ParticleSet& particles, const StepPairs& pairs,
                                        const Vec3& gravity_m_s2, double kinematic_viscosity_m2_s,
                                        double support_radius_m, std::vector<Vec3>& accel);

// XSPH (Monaghan 1989): v_i += eps sum_j m_j / rho_ij (v_j - v_i) W_ij, from the velocities before
// the update (a copy), rho_ij as above. eps = 0 leaves v unchanged.
void apply_xsph(ParticleSet& particles, const StepPairs& pairs, const Kernel& kernel,
                double xsph_factor, std::vector<Vec3>& scratch);

}  // namespace gsph::sph
