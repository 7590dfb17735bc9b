// The initial fluid of a case: the fluid blocks filled with cubic lattices of spacing 2r.
#pragma once
#include "core/particle_set.h"
#include "sim/case_settings.h"

namespace gsph::sim {

// Lattice points of every block (in block order, then z, y, x), with the block's velocity, the
// optional jitter, mass rho0 (2r)^3, density rho0, isotropic covariance r^2 I and id = index.
ParticleSet make_fluid_blocks(const CaseSettings& settings);

}  // namespace gsph::sim
