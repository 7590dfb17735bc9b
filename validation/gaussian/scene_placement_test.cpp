// Pins the scene's placement in the container (gaussian/scene_placement.h) and the up-axis turn of
// preparation (gaussian/prepare.h): a scene that does not fit is refused with its bounds and the
// box, on_floor puts the lowest centre at 2r + h above the floor, and up = -y takes the file's -y
// to +z for positions, covariances and the view-dependent colour.
#include <gtest/gtest.h>

#include <random>

#include "core/errors.h"
#include "gaussian/prepare.h"
#include "gaussian/scene_placement.h"
#include "gaussian/sh_rotation.h"
#include "gaussian/spherical_harmonics.h"

namespace gsph::gaussian {
namespace {

// Gaussians at the corners of [lo, hi] (and its centre), opaque, Sigma = 1e-6 I.
ParticleSet corner_scene(const Vec3& lo, const Vec3& hi) {
  ParticleSet s;
  s.resize(9);
  for (std::size_t i = 0; i < 8; ++i)
    s.position_m[i] = Vec3(i & 1 ? hi.x() : lo.x(), i & 2 ? hi.y() : lo.y(), i & 4 ? hi.z() : lo.z());
  s.position_m[8] = 0.5 * (lo + hi);
  for (std::size_t i = 0; i < 9; ++i) {
    s.opacity[i] = 1;
    s.covariance_m2[i] = 1e-6 * Mat3::Identity();
  }
  return s;
}

const ContainerBox kBox{Vec3(0, 0, 0), Vec3(1, 1, 0.8)};

TEST(ScenePlacement, SceneOutsideTheBoxIsRefusedWithItsBoundsAndTheBox) {
  const LatticeFluid fluid;  // h = 0.02
  // Centred at the origin (preparation's default centre): half of it below the floor.
  ParticleSet scene = corner_scene(Vec3(-0.25, -0.25, -0.1), Vec3(0.25, 0.25, 0.1));
  try {
    place_scene(scene, ScenePlacement::none, kBox, fluid, "scenes/bunny.ply");
    FAIL() << "a scene outside the box was accepted";
  } catch (const InputError& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("scenes/bunny.ply"), std::string::npos) << message;
    EXPECT_NE(message.find("[-0.25, -0.25, -0.1] .. [0.25, 0.25, 0.1] m"), std::string::npos)
        << message;
    EXPECT_NE(message.find("[0, 0, 0] .. [1, 1, 0.8] m"), std::string::npos) << message;
    EXPECT_NE(message.find("on_floor"), std::string::npos) << message;
  }
}

TEST(ScenePlacement, TheKernelSupportMustFitToo) {
  const LatticeFluid fluid;  // h = 0.02: 0.01 from the floor is too near, 0.03 is not
  ParticleSet near_floor = corner_scene(Vec3(0.3, 0.3, 0.01), Vec3(0.7, 0.7, 0.3));
  EXPECT_THROW(place_scene(near_floor, ScenePlacement::none, kBox, fluid, "s"), InputError);
  ParticleSet clear = corner_scene(Vec3(0.3, 0.3, 0.03), Vec3(0.7, 0.7, 0.3));
  const std::vector<Vec3> before = clear.position_m;
  EXPECT_EQ(place_scene(clear, ScenePlacement::none, kBox, fluid, "s"), Vec3::Zero());
  EXPECT_EQ(clear.position_m, before);  // none only checks
  // No container (boundary.model "none"): nothing to check.
  EXPECT_NO_THROW(place_scene(near_floor, ScenePlacement::none, std::nullopt, fluid, "s"));
}

TEST(ScenePlacement, OnFloorCentresTheSceneAndLiftsItsLowestPointToTheStatedHeight) {
  const LatticeFluid fluid;
  EXPECT_DOUBLE_EQ(floor_clearance_m(fluid), 2 * 0.005 + 4 * 0.005);
  ParticleSet scene = corner_scene(Vec3(-0.25, -0.2, -0.1), Vec3(0.25, 0.3, 0.1));
  place_scene(scene, ScenePlacement::on_floor, kBox, fluid, "s");
  Vec3 lo, hi;
  bounding_box(scene, lo, hi);
  EXPECT_NEAR(lo.z(), kBox.min_m.z() + floor_clearance_m(fluid), 1e-15);
  EXPECT_NEAR(0.5 * (lo.x() + hi.x()), 0.5, 1e-15);
  EXPECT_NEAR(0.5 * (lo.y() + hi.y()), 0.5, 1e-15);
  EXPECT_NEAR(hi.z() - lo.z(), 0.2, 1e-15);  // moved, not scaled
  // Too big for the box even on its floor: refused.
  ParticleSet big = corner_scene(Vec3(0, 0, 0), Vec3(1, 0.5, 0.5));
  EXPECT_THROW(place_scene(big, ScenePlacement::on_floor, kBox, fluid, "s"), InputError);
  EXPECT_THROW(place_scene(scene, ScenePlacement::on_floor, std::nullopt, fluid, "s"), InputError);
  // A stated height (scene.prepare.floor_height_m) instead of the least one.
  ParticleSet lifted = corner_scene(Vec3(-0.25, -0.2, -0.1), Vec3(0.25, 0.3, 0.1));
  place_scene(lifted, ScenePlacement::on_floor, kBox, fluid, "s", 0.1);
  bounding_box(lifted, lo, hi);
  EXPECT_NEAR(lo.z(), kBox.min_m.z() + 0.1, 1e-15);
}

// One degree-1 Gaussian: its file frame's -y must become +z.
TEST(PrepareUpAxis, MinusYUpTakesTheFileMinusYToPlusZ) {
  ParticleSet file;
  file.sh_degree = 1;
  file.resize(2);
  file.position_m[0] = Vec3(0.1, -2.0, 0.3);  // far along -y: must end far along +z
  file.position_m[1] = Vec3(0, 0, 0);
  std::mt19937 rng(4);
  std::uniform_real_distribution<float> u(-1, 1);
  for (float& c : file.sh_coefficients) c = u(rng);
  for (std::size_t i = 0; i < 2; ++i) {
    file.opacity[i] = 1;
    file.covariance_m2[i] = Vec3(1e-4, 4e-4, 9e-4).asDiagonal();  // longest along y
  }
  PrepareSettings settings;
  settings.normalize = false;
  settings.up = UpAxis::minus_y;
  PrepareReport report;
  const ParticleSet out = prepare_scene(file, settings, &report);
  EXPECT_EQ(out.position_m[0], Vec3(0.1, 0.3, 2.0));  // exact: the turn's entries are 0 and +-1
  const Mat3 expected_sigma = Vec3(1e-4, 9e-4, 4e-4).asDiagonal();  // y's variance now along z
  EXPECT_EQ(out.covariance_m2[0], expected_sigma);
  // The colour seen looking along +z in the turned scene is the file's along -y, and so on for
  // every direction: the SH ride with the turn.
  ASSERT_EQ(out.deformation.size(), 2u);
  for (const Vec3& d : {Vec3(0, 0, 1), Vec3(0, 1, 0), Vec3(0.6, 0, 0.8), Vec3(0.48, -0.6, 0.64)}) {
    const Eigen::Vector3f seen = sh_to_color_with_flow(1, &out.sh_coefficients[0], out.deformation[0], d);
    const Vec3 file_direction = up_axis_rotation(UpAxis::minus_y).transpose() * d;
    const Eigen::Vector3f trained = sh_to_color(1, &file.sh_coefficients[0], file_direction);
    EXPECT_LT((seen - trained).cwiseAbs().maxCoeff(), 1e-6) << d.transpose();
  }
  const Eigen::Vector3f along_up =
      sh_to_color_with_flow(1, &out.sh_coefficients[0], out.deformation[0], Vec3(0, 0, 1));
  const Eigen::Vector3f file_minus_y = sh_to_color(1, &file.sh_coefficients[0], Vec3(0, -1, 0));
  EXPECT_LT((along_up - file_minus_y).cwiseAbs().maxCoeff(), 1e-6);
}

TEST(PrepareUpAxis, EveryChoiceTakesItsAxisToPlusZ) {
  const std::pair<UpAxis, Vec3> axes[] = {{UpAxis::plus_z, Vec3(0, 0, 1)}, {UpAxis::minus_z, Vec3(0, 0, -1)},
                                          {UpAxis::plus_y, Vec3(0, 1, 0)}, {UpAxis::minus_y, Vec3(0, -1, 0)},
                                          {UpAxis::plus_x, Vec3(1, 0, 0)}, {UpAxis::minus_x, Vec3(-1, 0, 0)}};
  for (const auto& [up, axis] : axes) {
    const Mat3 r = up_axis_rotation(up);
    EXPECT_EQ(r * axis, Vec3(0, 0, 1));
    EXPECT_EQ(r.determinant(), 1.0);  // proper: the SH turn with it
  }
}

// The up turn comes first, the rotation about rotation_axis second (in the z-up frame).
TEST(PrepareUpAxis, UpTurnComesBeforeTheRotation) {
  ParticleSet file;
  file.resize(2);
  file.position_m[0] = Vec3(0, -1, 0);
  file.position_m[1] = Vec3(1, 0, 0);
  for (std::size_t i = 0; i < 2; ++i) file.opacity[i] = 1;
  PrepareSettings settings;
  settings.normalize = false;
  settings.up = UpAxis::minus_y;
  settings.rotation_axis = Vec3(0, 0, 1);
  settings.rotation_angle_deg = 90;
  const ParticleSet out = prepare_scene(file, settings);
  EXPECT_LT((out.position_m[0] - Vec3(0, 0, 1)).norm(), 1e-15);  // up stays up under a z turn
  EXPECT_LT((out.position_m[1] - Vec3(0, 1, 0)).norm(), 1e-15);  // x turned to y about z
}

}  // namespace
}  // namespace gsph::gaussian
