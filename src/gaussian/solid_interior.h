// The seeds of the solid filling: the smoothed-opacity field on the coarse grid marks the surface
// band and a flood fill finds the exterior; a second flood fill on the seed lattice carries the
// exterior through the band up to the Gaussians. Lattice points that are not exterior and lie at
// least a margin inside the outer surface become seeds: a margin behind the tangent planes of the
// nearest outer Gaussians (normal: the shortest axis if flat and facing the exterior), or a margin
// farther from the exterior than the nearest one; never nearer the exterior than half the sealing
// distance plus the margin.
#pragma once
#include <cstdint>
#include <span>
#include <vector>

#include "core/types.h"
#include "gaussian/point_kd_tree.h"
#include "gaussian/smoothed_opacity.h"

namespace gsph::gaussian {

struct SolidInteriorParameters {
  SmoothedOpacityParameters field;
  double grid_spacing_m = 0;     // coarse grid of the field (4r)
  double opacity_threshold = 0;  // band: field above this
  double lattice_spacing_m = 0;  // seed lattice (2r); the grid spacing must be a multiple of it
  double margin_m = 0;           // least depth of a seed behind the surface
};

struct SolidInteriorSeeds {
  std::vector<Vec3> positions;  // lattice order, z slowest
  // Per surface Gaussian: 1 if it lies on the outer surface (among the nearest Gaussians of an
  // exterior lattice point), 0 if it is buried inside the volume (a trained 3DGS scene has such
  // Gaussians inside objects). Only outer ones bound the seeds.
  std::vector<std::uint8_t> on_outer_surface;
  std::size_t buried_gaussians = 0;
  double sealing_distance_m = 0;  // lattice points this near a Gaussian close the exterior fill
  std::size_t grid_nodes = 0;
  std::size_t band_nodes = 0;
  std::size_t exterior_nodes = 0;
  std::size_t enclosed_nodes = 0;
};

// `surface` holds the surface Gaussians' centres, `opacity` and `covariance_m2` their opacities
// and covariances (aligned with the tree's points), and [box_min, box_max]
// is their bounding box. The coarse grid covers the box grown by the neighbour radius plus two
// spacings, so that its border lies outside the band.
SolidInteriorSeeds solid_interior_seeds(const PointKdTree& surface, std::span<const double> opacity,
                                        std::span<const Mat3> covariance_m2,
                                        const Vec3& box_min_m, const Vec3& box_max_m,
                                        const SolidInteriorParameters& parameters);

}  // namespace gsph::gaussian
