// The velocity change that both DFSPH solves apply for a field of stiffnesses q_i = p_i / rho_i^2:
// dv_i = -scale * ( sum_j m_j (q_i + q_j) gradW_ij + c sum_b rho0 Psi_b q_i gradW_ib )
// (Bender & Koschier 2017, Eq. 9 and Eq. 12; the boundary term carries the pressure of i onto the
// static boundary particle as in Akinci et al. 2012, c = pairs.boundary_pressure_factor times,
// the same c as in the DFSPH factor). The fluid part is pairwise antisymmetric: it conserves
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

// The same rate, handed to finish(i, s_i) inside the parallel loop that computes it, so that a
// solve's per-particle error needs no pass of its own. finish may write only particle i's data.
template <class Finish>
void for_each_density_rate(const ParticleSet& particles, const StepPairs& pairs, Finish&& finish) {
  const std::size_t n = particles.size();
  const NeighborList& fluid = pairs.neighbors.fluid;
  const NeighborList& boundary = pairs.neighbors.boundary;
  const Vec3* velocity = particles.velocity_m_s.data();
  const double* mass = particles.mass_kg.data();
  const PairGradient* fluid_grad_w = pairs.kernels.fluid_grad_w.data();
  const Vec3* boundary_grad_w = pairs.kernels.boundary_grad_w.data();
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3 v_i = velocity[i];
    double sum = 0;
    for (Index k = fluid.offsets[i]; k < fluid.offsets[i + 1]; ++k) {
      const Index j = fluid.indices[k];
      sum += mass[j] * (v_i - velocity[j]).dot(fluid_grad_w[k].cast<double>());
    }
    for (Index k = boundary.offsets[i]; k < boundary.offsets[i + 1]; ++k)
      sum += pairs.boundary_mass_kg[boundary.indices[k]] * v_i.dot(boundary_grad_w[k]);
    finish(i, sum);
  }
}

// Average over all particles of a per-particle error, summed in index order (deterministic).
double average_in_order(std::span<const double> values);

}  // namespace gsph::sph
