// The known part of the mirrored boundary pressure (BoundaryPressure::mirrored_hydrostatic):
// with p_b = p_i + rho_i g.(x_b - x_i) (Adami, Hu & Adams 2012, Eq. 27, static wall) the wall term
// of the pressure force -sum_b m_b (p_i + p_b) / rho_i^2 gradW_ib splits into 2 q_i, which the
// solves carry (StepPairs::boundary_pressure_factor = 2), and
//   a_i = -sum_b m_b g.(x_b - x_i) / rho_i gradW_ib,
// which depends on no pressure: the weight of the fluid a wall holds up, added to the
// non-pressure accelerations before the velocity prediction.
#pragma once
#include <span>
#include <vector>

#include "core/particle_set.h"
#include "sph/pair_kernels.h"

namespace gsph::sph {

// accel[i] += a_i for every fluid particle (accel sized to the fluid already).
void add_wall_hydrostatic_accelerations(const ParticleSet& particles, const StepPairs& pairs,
                                        std::span<const Vec3> boundary_positions_m,
                                        const Vec3& gravity_m_s2, std::vector<Vec3>& accel);

}  // namespace gsph::sph
