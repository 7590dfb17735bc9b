// Inside/outside test of the solid filling: the exterior is every grid node reachable from the
// grid's border through nodes outside the surface band (6-connected flood fill); what the fill
// does not reach is enclosed by the band.
#pragma once
#include <cstdint>
#include <vector>

#include "gaussian/centered_lattice.h"

namespace gsph::gaussian {

enum class NodeRegion : std::uint8_t { exterior, band, enclosed };

// band[n] = 1 for the surface-band nodes (linear index of `grid`). Deterministic (breadth-first
// from the border nodes in linear order).
std::vector<NodeRegion> classify_nodes(const CenteredLattice& grid,
                                       const std::vector<std::uint8_t>& band);

}  // namespace gsph::gaussian
