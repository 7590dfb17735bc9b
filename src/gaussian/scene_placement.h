// Where a prepared scene sits in the case's container: it must lie inside the box with the kernel
// support to spare (a particle nearer a wall than h, or outside it, starts in the wall), either
// as preparation left it (place = none: only checked) or moved onto the floor (on_floor).
#pragma once
#include <optional>
#include <string>

#include "core/particle_set.h"
#include "gaussian/lattice_fluid.h"
#include "gaussian/prepare.h"

namespace gsph::gaussian {

// The inner faces of the container (the case's boundary.box_min_m / box_max_m).
struct ContainerBox {
  Vec3 min_m = Vec3::Zero();
  Vec3 max_m = Vec3::Constant(1.0);
};

// on_floor: the height of the scene's lowest centre above the floor, one particle diameter 2r
// plus the kernel support h, so the lowest particle's whole support is fluid-free wall distance.
double floor_clearance_m(const LatticeFluid& fluid);

// Applies `place` to the scene's positions (covariances and SH do not change under a shift) and
// checks the result; returns the shift. on_floor centres the bounding box on the box in x and y
// and puts its lowest centre `floor_height_m` above box_min_m.z (0: floor_clearance_m).
// InputError naming `scene_name`, the scene's bounds and the box if the bounds widened by h are
// not inside the box, or if on_floor is asked for without a box. No box: nothing is checked.
Vec3 place_scene(ParticleSet& scene, ScenePlacement place, const std::optional<ContainerBox>& box,
                 const LatticeFluid& fluid, const std::string& scene_name,
                 double floor_height_m = 0);

}  // namespace gsph::gaussian
