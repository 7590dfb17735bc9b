// The velocity change that both DFSPH solves apply for a field of stiffnesses q_i = p_i / rho_i^2:
// dv_i = -scale * ( sum_j m_j (q_i + q_j) gradW_ij + sum_b rho0 Psi_b q_i gradW_ib )
// (Bender & Koschier 2017, Eq. 9 and Eq. 12; the boundary term mirrors the pressure of i onto the
// static boundary particle as in Akinci et al. 2012, with a single factor so that it matches the
// boundary term of the DFSPH factor). The fluid part is pairwise antisymmetric: it conserves
// momentum to round-off.
#pragma once
#include <span>

#include "core/particle_set.h"
#include "sph/pair_kernels.h"

namespace gsph::sph {

// v_i += dv_i for every particle; `scale` is the time step: both solves express q in units of
// p / rho^2 (m^5 / (kg s^2)).
void apply_stiffness_to_velocities(ParticleSet& particles, const StepPairs& pairs,
                                   std::span<const double> stiffness, double scale);

// Predicted rate of density change: s_i = sum_j m_j (v_i - v_j).gradW_ij + sum_b m_b v_i.gradW_ib
// (BK17 Eq. 7 with static boundary particles, Akinci 2012), in kg/m^3/s.
void compute_density_rate(const ParticleSet& particles, const StepPairs& pairs,
                          std::span<double> rate);

// Average over all particles of a per-particle error, summed in index order (deterministic).
double average_in_order(std::span<const double> values);

}  // namespace gsph::sph
