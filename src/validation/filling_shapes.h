// Test shapes for the internal filling, generated in code with known interiors: surface-like
// Gaussians (flattened along the surface normal, varied opacity and colour) on a sphere, a torus
// and a box, each with its analytic signed distance and volume.
#pragma once
#include <functional>
#include <string>

#include "core/particle_set.h"

namespace gsph::validation {

struct TestShape {
  std::string name;
  ParticleSet surface;                        // the surface Gaussians (SH degree 0)
  std::function<double(const Vec3&)> signed_distance_m;  // < 0 inside
  std::function<double(double)> inset_volume_m3;          // volume of {signed distance < -m}
};

// Opacities uniform in [0.3, 1.0] (a few below the 0.40 band threshold, as in trained scenes),
// each Gaussian flattened: tangent standard deviation 0.5 * spacing, normal one 0.05 * spacing.
TestShape sphere_shell(double radius_m, double spacing_m);
TestShape torus_shell(double major_radius_m, double minor_radius_m, double spacing_m);
TestShape box_shell(const Vec3& half_extent_m, double spacing_m);

}  // namespace gsph::validation
