// Symplectic Euler time integration of DFSPH (Bender & Koschier 2017, Algorithm 1): the velocity
// is advanced first (v* = v + dt a), the position with the new velocity (x += dt v).
#pragma once
#include <span>

#include "core/particle_set.h"

namespace gsph::sph {

// v_i += dt * accel_i
void predict_velocities(ParticleSet& particles, std::span<const Vec3> accel_m_s2, double dt_s);

// x_i += dt * v_i
void advect_positions(ParticleSet& particles, double dt_s);

}  // namespace gsph::sph
