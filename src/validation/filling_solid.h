// The filling_solid validation case: the internal filling on test shapes with known interiors
// (sphere, torus, box) and on the shipped donut scene. Solid mode must fill the shape shrunk by
// its margin (count within 3 % of volume / (2r)^3), seed nothing outside and be deterministic;
// the paper's rule is measured (how thick its shell is).
#pragma once
#include <string>

#include "gaussian/filling.h"
#include "validation/case_result.h"
#include "validation/filling_shapes.h"

namespace gsph::validation {

struct ShapeFillMetrics {
  std::size_t seeds = 0;
  double analytic_count = 0;        // inset volume / (2r)^3
  std::size_t seeds_outside = 0;    // signed distance >= 0
  double min_depth_over_r = 0;      // smallest depth of a seed below the surface, / r
  double max_depth_outside_over_r = 0;  // paper mode: largest distance of a seed outside, / r
  std::size_t missed_deep_points = 0;  // lattice points at depth >= margin + 2r without a seed
  double max_seed_surface_distance_over_r = 0;  // to the nearest surface Gaussian
};

// Seeds of `filled` (seeded == 1) against the shape; lattice spacing 2r centred like the filling.
ShapeFillMetrics measure_shape_fill(const TestShape& shape, const ParticleSet& filled,
                                    double particle_radius_m, double margin_m);

// The shipped donut scene (cases/scenes/gshairlod_donut_fused.ply), read with the project's reader.
std::string donut_scene_path();

CaseResult run_filling_solid(const CaseOptions& options);

}  // namespace gsph::validation
