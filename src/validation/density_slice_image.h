// The slice picture of the filling ablation (the paper's Fig. 2): the particles of a thin slab,
// seen along the slab normal, each drawn as a disc of radius r coloured by rho / rho0
// (blue 0 -> light grey 1 -> red 2 and above), on a dark background, with a colour bar at the bottom.
#pragma once
#include <span>
#include <string>

#include "core/types.h"

namespace gsph::validation {

struct SliceView {
  Vec3 centre_m = Vec3::Zero();
  int normal_axis = 2;           // the slab is |x[normal_axis] - centre| <= half_thickness
  double half_thickness_m = 0;
  double half_width_m = 1;       // the picture shows centre +- half_width in the other two axes
  int size_px = 512;
};

// Colour of rho / rho0 in the picture's map.
Vec3 density_colour(double relative_density);

// Writes the PNG atomically (render/png_image.h). Returns how many particles were drawn.
std::size_t write_density_slice(const std::string& path, std::span<const Vec3> positions_m,
                                std::span<const double> relative_density, double particle_radius_m,
                                const SliceView& view);

}  // namespace gsph::validation
