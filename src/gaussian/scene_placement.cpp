#include "gaussian/scene_placement.h"

#include <sstream>

#include "core/errors.h"

namespace gsph::gaussian {

namespace {

std::string format_box(const Vec3& lo, const Vec3& hi) {
  std::ostringstream out;
  out << "[" << lo.x() << ", " << lo.y() << ", " << lo.z() << "] .. [" << hi.x() << ", " << hi.y()
      << ", " << hi.z() << "] m";
  return out.str();
}

}  // namespace

double floor_clearance_m(const LatticeFluid& fluid) {
  return fluid.spacing_m() + fluid.support_radius_m();
}

Vec3 place_scene(ParticleSet& scene, ScenePlacement place, const std::optional<ContainerBox>& box,
                 const LatticeFluid& fluid, const std::string& scene_name,
                 double floor_height_m) {
  if (!box) {
    if (place == ScenePlacement::on_floor)
      throw InputError(scene_name, "scene.prepare.place",
                       "\"none\" without a container (boundary.model \"none\" has no floor)",
                       "\"on_floor\"");
    return Vec3::Zero();
  }
  Vec3 lo, hi;
  bounding_box(scene, lo, hi);
  Vec3 shift = Vec3::Zero();
  if (place == ScenePlacement::on_floor) {
    const Vec3 box_centre = 0.5 * (box->min_m + box->max_m);
    const Vec3 scene_centre = 0.5 * (lo + hi);
    shift.x() = box_centre.x() - scene_centre.x();
    shift.y() = box_centre.y() - scene_centre.y();
    const double height = floor_height_m > 0 ? floor_height_m : floor_clearance_m(fluid);
    shift.z() = box->min_m.z() + height - lo.z();
    for (Vec3& x : scene.position_m) x += shift;
    bounding_box(scene, lo, hi);
  }
  const double h = fluid.support_radius_m();
  const bool inside = ((lo.array() - h) >= box->min_m.array()).all() &&
                      ((hi.array() + h) <= box->max_m.array()).all();
  if (!inside) {
    std::ostringstream expected;
    expected << "a scene inside the container " << format_box(box->min_m, box->max_m)
             << " with the kernel support h = " << h
             << " m to spare on every side (move it with scene.prepare.center_m / "
                "longest_side_m, or set scene.prepare.place = \"on_floor\")";
    throw InputError(scene_name, "scene.prepare", expected.str(),
                     "the prepared scene's bounds " + format_box(lo, hi));
  }
  return shift;
}

}  // namespace gsph::gaussian
