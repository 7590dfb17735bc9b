// SPH densities and the DFSPH factor of every fluid particle, boundary particles included
// (Bender & Koschier 2017, Eq. 11; Akinci et al. 2012, Eq. 6).
#pragma once
#include <span>
#include <vector>

#include "core/particle_set.h"
#include "sph/pair_kernels.h"

namespace gsph::sph {

// Writes particles.density_kg_m3 and factor[i] (resized to n):
//   rho_i    = m_i W(0) + sum_j m_j W_ij + sum_b rho0 Psi_b W_ib
//   factor_i = 1 / ( |sum_j m_j gradW_ij + sum_b rho0 Psi_b gradW_ib|^2 + sum_j |m_j gradW_ij|^2 )
// with c = pairs.boundary_pressure_factor != 1 the first term is (F + B).(F + c B), F and B the
// fluid and boundary sums, because the boundary pressure term then carries c q_i.
// factor_i is the paper's alpha_i / rho_i: with it the stiffness of a solve is
// q_i = (error_i / dt^k) * factor_i = p_i / rho_i^2 directly. Boundary particles do not move, so they
// appear only in the first (own-particle) term. factor_i = 0 for a particle without neighbours.
// The fluid sums come from pairs.kernels.fluid_sums (compute_pair_kernels on these particles).
void compute_density_and_factor(ParticleSet& particles, const StepPairs& pairs,
                                std::vector<double>& factor);

}  // namespace gsph::sph
