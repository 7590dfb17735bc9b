// Preparation of a trained 3DGS scene before filling: drop nearly transparent Gaussians, turn the
// scene (its up axis to +z, then the rotation about `rotation_axis`) and normalise it (centre +
// uniform scale), with the covariances transformed consistently, Sigma' = s^2 R Sigma R^T.
#pragma once
#include "core/particle_set.h"
#include "core/settings_fields.h"

namespace gsph::gaussian {

// The axis of the .ply that points up in the scene; preparation turns it to +z (the simulation's
// up, against the default gravity). COLMAP / 3DGS-trained scenes are usually -y up.
enum class UpAxis { plus_z, minus_z, plus_y, minus_y, plus_x, minus_x };

// Where the prepared scene goes in the case's container (gaussian/scene_placement.h): none keeps
// it where preparation put it (it must fit in the box); on_floor moves it onto the floor.
enum class ScenePlacement { none, on_floor };

struct PrepareSettings {
  UpAxis up = UpAxis::plus_z;          // the file's up axis; +z: the scene is not turned for it
  double min_opacity = 0.02;     // drop Gaussians with opacity below this (the paper's code: 0.02)
  Vec3 rotation_axis = Vec3(1, 0, 0);  // axis of the scene rotation (need not be unit length)
  double rotation_angle_deg = 0;       // degrees, right-handed about rotation_axis; 0 = no turn
  bool normalize = true;               // centre the bounding box at `center_m` and scale it
  double longest_side_m = 1.0;         // longest bounding-box side after scaling (paper's code: 1)
  Vec3 center_m = Vec3::Zero();        // where the bounding-box centre goes
  ScenePlacement place = ScenePlacement::none;  // none: only check that the scene fits the box
  double floor_height_m = 0;  // on_floor: the lowest centre's height above the floor; 0: 2r + h
};

template <class V>
void visit_fields(V& v, PrepareSettings& s) {
  v.choice("up", s.up,
           {{"+z", UpAxis::plus_z}, {"-z", UpAxis::minus_z}, {"+y", UpAxis::plus_y},
            {"-y", UpAxis::minus_y}, {"+x", UpAxis::plus_x}, {"-x", UpAxis::minus_x}},
           "the file's up axis, turned to +z before rotation_axis/angle (COLMAP scenes: -y)");
  v.number("min_opacity", s.min_opacity, Range::closed(0, 1), "opacity in [0, 1]");
  v.vec3("rotation_axis", s.rotation_axis, Range::any(), "direction (normalised here)");
  v.number("rotation_angle_deg", s.rotation_angle_deg, Range::closed(-360, 360), "degrees");
  v.boolean("normalize", s.normalize, "centre and scale the scene");
  v.number("longest_side_m", s.longest_side_m, Range::positive(), "m");
  v.vec3("center_m", s.center_m, Range::any(), "m");
  v.choice("place", s.place, {{"none", ScenePlacement::none}, {"on_floor", ScenePlacement::on_floor}},
           "none (check that it fits the container) | on_floor (centre on the floor of the box)");
  v.number("floor_height_m", s.floor_height_m, Range::non_negative(),
           "m, on_floor: lowest centre above the floor (0: the least, 2r + h)");
}

// The transform applied, x' = scale * R x + translation, and what was dropped. R = R_angle R_up:
// the up-axis turn first, then the rotation about rotation_axis (in the z-up frame).
struct PrepareReport {
  std::size_t input_count = 0;
  std::size_t dropped_low_opacity = 0;
  Mat3 rotation = Mat3::Identity();
  double scale = 1;
  Vec3 translation_m = Vec3::Zero();
};

// The culled, turned and normalised scene (fields other than position and covariance copied).
// A rotation of a scene with SH degree >= 1 (or with a deformation) sets deformation F = R F, so
// that the view-dependent colour turns with the scene.
// InputError if the rotation axis is zero while an angle is set, or if nothing is left after the
// opacity cut, or the scene is a single point and cannot be normalised.
ParticleSet prepare_scene(const ParticleSet& scene, const PrepareSettings& settings,
                          PrepareReport* report = nullptr);

// The exact rotation (entries 0 and +-1) that takes the file's `up` axis to +z.
Mat3 up_axis_rotation(UpAxis up);

// Axis-aligned bounding box of the centres. Requires a non-empty set.
void bounding_box(const ParticleSet& particles, Vec3& min_m, Vec3& max_m);

}  // namespace gsph::gaussian
