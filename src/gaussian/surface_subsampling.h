// Thinning of the trained surface Gaussians before filling, so that the surface layer does not
// double the SPH density: one Gaussian per cell of the 2r seed lattice (the most opaque), or the
// paper code's random fraction (40 %) with a fixed seed. Kept Gaussians keep their trained Sigma.
#pragma once
#include <cstdint>
#include <vector>

#include "core/particle_set.h"
#include "gaussian/centered_lattice.h"

namespace gsph::gaussian {

enum class SurfaceSubsampling { none, voxel, random_fraction };

// Indices (ascending) of the kept Gaussians: in every cell of side `lattice.spacing_m` centred on
// a point of `lattice` (the seed lattice), the most opaque one (ties: the lower index).
std::vector<Index> keep_most_opaque_per_cell(const ParticleSet& surface,
                                             const CenteredLattice& lattice);

// Indices (ascending) of a random subset: each Gaussian is kept with probability `fraction`,
// decided by a 64-bit Mersenne Twister seeded with `seed` (the same on every platform).
std::vector<Index> keep_random_fraction(std::size_t count, double fraction, std::uint64_t seed);

}  // namespace gsph::gaussian
