// Pins render/camera.h: a Gaussian at a known world point lands on the pixel the NeRF-Synthetic
// (Blender/OpenGL) convention predicts, transforms_*.json files are read with clear errors, and an
// orbit camera's frames are consistent with rotating the scene the other way.
#include "render/camera.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <numbers>
#include <tuple>

#include "core/errors.h"
#include "render/rasterizer.h"
#include "scene_builders.h"

namespace gsph::render {
namespace {

// A camera-to-world matrix in the OpenGL convention (x right, y up, looking along -z), built here
// from its definition, independently of camera.cpp.
Eigen::Matrix4d opengl_camera_to_world(const Vec3& eye, const Vec3& target, const Vec3& up) {
  const Vec3 backward = (eye - target).normalized();
  const Vec3 right = up.cross(backward).normalized();
  const Vec3 camera_up = backward.cross(right);
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m.block<3, 1>(0, 0) = right;
  m.block<3, 1>(0, 1) = camera_up;
  m.block<3, 1>(0, 2) = backward;
  m.block<3, 1>(0, 3) = eye;
  return m;
}

std::string write_transforms(const std::string& name, const std::string& text) {
  const std::string path = std::string(GSPH_BINARY_DIR) + "/" + name;
  std::ofstream(path) << text;
  return path;
}

TEST(Camera, GaussianLandsOnThePixelTheNerfSyntheticConventionPredicts) {
  // NeRF-Synthetic: p_cam = inverse(transform_matrix) p; the camera looks along -z with y up;
  // focal = W / (2 tan(camera_angle_x / 2)); u = W/2 + f x/(-z), v = H/2 - f y/(-z) (rows go
  // down). The lego scene's camera_angle_x and a camera 4 m out, as in its training set.
  const double angle_x = 0.6911112070083618;
  const Eigen::Matrix4d c2w = opengl_camera_to_world(Vec3(1.2, -3.6, 1.5), Vec3(0, 0, 0.3), Vec3(0, 0, 1));
  std::ostringstream json;
  json.precision(17);
  json << "{\"camera_angle_x\": " << angle_x << ", \"frames\": [{\"file_path\": \"./train/r_0\", "
       << "\"rotation\": 0.0126, \"transform_matrix\": [";
  for (int r = 0; r < 4; ++r)
    json << (r ? "," : "") << "[" << c2w(r, 0) << "," << c2w(r, 1) << "," << c2w(r, 2) << "," << c2w(r, 3) << "]";
  json << "]}]}";
  const NerfSyntheticCameras cameras = read_nerf_synthetic_cameras(write_transforms("transforms_test.json", json.str()));
  ASSERT_EQ(cameras.frames.size(), 1u);
  EXPECT_EQ(cameras.frames[0].file_path, "./train/r_0");
  const int width = 160, height = 120;
  const Camera camera = camera_from_opengl_camera_to_world(cameras.frames[0].transform_matrix,
                                                           cameras.camera_angle_x_rad, width, height);
  const double focal = 0.5 * width / std::tan(0.5 * angle_x);
  for (const Vec3& world : {Vec3(0.31, 0.22, 0.41), Vec3(-0.5, 0.1, 0.0), Vec3(0.2, -0.3, 0.9)}) {
    const Eigen::Vector4d p = c2w.inverse() * world.homogeneous();
    const double u = 0.5 * width + focal * p.x() / -p.z();
    const double v = 0.5 * height - focal * p.y() / -p.z();
    ParticleSet scene;
    scene.resize(0);
    test::add_gaussian(scene, world, 1e-4 * Mat3::Identity(), 0.9, Eigen::Vector3f(1, 1, 1));
    const Image image = rasterize(scene, camera, {});
    int best = 0;
    double sum = 0, sum_x = 0, sum_y = 0;
    for (int k = 0; k < width * height; ++k) {
      if (image.alpha[k] > image.alpha[best]) best = k;
      sum += image.alpha[k];
      sum_x += image.alpha[k] * (k % width + 0.5);
      sum_y += image.alpha[k] * (k / width + 0.5);
    }
    EXPECT_EQ(best % width, int(std::floor(u))) << "u = " << u;
    EXPECT_EQ(best / width, int(std::floor(v))) << "v = " << v;
    // The intensity centroid is the projected mean up to the asymmetric cut-off of the sampled
    // footprint at alpha = 1/255: at most (1/255) * (a few edge pixels) / (total weight ~ 20),
    // a few hundredths of a pixel; 0.05 px.
    EXPECT_NEAR(sum_x / sum, u, 0.05);
    EXPECT_NEAR(sum_y / sum, v, 0.05);
    EXPECT_NEAR(project_to_image(camera, world).x(), u, 1e-9);
    EXPECT_NEAR(project_to_image(camera, world).y(), v, 1e-9);
  }
}

TEST(Camera, MalformedTransformsFileNamesTheKey) {
  const std::string missing = write_transforms("transforms_bad1.json", R"({"frames": []})");
  try {
    read_nerf_synthetic_cameras(missing);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("camera_angle_x"), std::string::npos) << e.what();
  }
  const std::string short_matrix = write_transforms(
      "transforms_bad2.json", R"({"camera_angle_x": 0.7, "frames": [{"transform_matrix": [[1,0,0],[0,1,0]]}]})");
  try {
    read_nerf_synthetic_cameras(short_matrix);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("frames[0].transform_matrix"), std::string::npos) << e.what();
  }
}

TEST(Camera, NonRigidTransformMatrixIsRefused) {
  // The camera transposes the rotation to invert it, so only a rigid camera-to-world is usable;
  // a genuine one (round-off 1e-17 here) passes the 1e-4 orthonormality test, the others fail.
  const Eigen::Matrix4d rigid = opengl_camera_to_world(Vec3(1.2, -3.6, 1.5), Vec3(0, 0, 0.3), Vec3(0, 0, 1));
  auto message_for = [](const std::string& name, const Eigen::Matrix4d& m) -> std::string {
    std::ostringstream json;
    json.precision(17);
    json << "{\"camera_angle_x\": 0.69, \"frames\": [{\"transform_matrix\": [";
    for (int r = 0; r < 4; ++r)
      json << (r ? "," : "") << "[" << m(r, 0) << "," << m(r, 1) << "," << m(r, 2) << "," << m(r, 3) << "]";
    json << "]}]}";
    try {
      read_nerf_synthetic_cameras(write_transforms(name, json.str()));
    } catch (const InputError& e) {
      return e.what();
    }
    return "";
  };
  EXPECT_EQ(message_for("transforms_rigid.json", rigid), "");
  Eigen::Matrix4d singular = rigid;
  singular.topLeftCorner<3, 3>().setZero();
  Eigen::Matrix4d scaled = rigid;
  scaled.topLeftCorner<3, 3>() *= 1.001;
  Eigen::Matrix4d mirrored = rigid;
  mirrored.col(0) *= -1;
  Eigen::Matrix4d projective = rigid;
  projective(3, 2) = 0.5;
  for (const auto& [name, m, text] :
       {std::tuple{"transforms_singular.json", singular, "(singular)"},
        std::tuple{"transforms_scaled.json", scaled, "orthonormal, det +1"},
        std::tuple{"transforms_mirrored.json", mirrored, "det -1"},
        std::tuple{"transforms_projective.json", projective, "last row"}}) {
    const std::string message = message_for(name, m);
    EXPECT_NE(message.find("frames[0].transform_matrix"), std::string::npos) << name << ": " << message;
    EXPECT_NE(message.find(text), std::string::npos) << name << ": " << message;
  }
}

TEST(OrbitCamera, LooksAtTheCentreFromTheRadius) {
  // Geometry of every frame: distance = radius, centre on the image centre, elevation as set;
  // after 360/step frames the camera is back (round-off of cos/sin: 1e-12).
  OrbitCameraSettings orbit;
  orbit.centre_m = Vec3(0.1, -0.2, 0.3);
  orbit.radius_m = 2.5;
  orbit.elevation_deg = 30;
  orbit.azimuth_step_deg = 15;
  for (int frame = 0; frame <= 24; ++frame) {
    const Camera camera = orbit_camera(orbit, frame, 80, 60);
    const Vec3 offset = camera.position_m() - orbit.centre_m;
    EXPECT_NEAR(offset.norm(), 2.5, 1e-12);
    EXPECT_NEAR(std::asin(offset.z() / offset.norm()), std::numbers::pi / 6, 1e-12);
    const Eigen::Vector2d centre = project_to_image(camera, orbit.centre_m);
    EXPECT_NEAR(centre.x(), 40, 1e-9);
    EXPECT_NEAR(centre.y(), 30, 1e-9);
    // Azimuth advances by the step: angle of the horizontal offset.
    const double azimuth = std::atan2(offset.y(), offset.x()) * 180 / std::numbers::pi;
    EXPECT_NEAR(std::remainder(azimuth - (orbit.azimuth_deg + 15 * frame), 360.0), 0, 1e-9);
  }
  const Camera first = orbit_camera(orbit, 0, 80, 60), back = orbit_camera(orbit, 24, 80, 60);
  EXPECT_LT((first.world_to_camera_rotation - back.world_to_camera_rotation).norm(), 1e-12);
  EXPECT_LT((first.position_m() - back.position_m()).norm(), 1e-12);
  // Up stays up: the world up axis projects upward (negative image y) for a camera above.
  const Camera camera = orbit_camera(orbit, 3, 80, 60);
  EXPECT_LT(project_to_image(camera, orbit.centre_m + Vec3(0, 0, 0.1)).y(), 30);
}

TEST(OrbitCamera, FrameKSeesTheSceneRotatedBackByKSteps) {
  // Moving the camera by k steps about the up axis is the same as rotating the scene by -k steps
  // about that axis through the centre (degree-0 colours do not depend on direction). The two
  // images differ by the double->float rounding of the projected means (~1e-6 px relative),
  // which moves pixel values by < 1e-5; 1e-4 allows for that. A threshold flip (a contribution
  // crossing 1/255) would show as >= 4e-3 and fail.
  OrbitCameraSettings orbit;
  orbit.centre_m = Vec3(0, 0, 0.2);
  orbit.radius_m = 3;
  orbit.elevation_deg = 25;
  orbit.azimuth_step_deg = 7;
  ParticleSet scene = test::random_scene(5, 60, 0, 0.6, 0.6, -0.4, 0.6, 0.03, 0.12);
  const int frame = 5;
  const double angle = -frame * orbit.azimuth_step_deg * std::numbers::pi / 180;
  const Mat3 rotation = Eigen::AngleAxisd(angle, Vec3::UnitZ()).toRotationMatrix();
  ParticleSet rotated = scene;
  for (std::size_t i = 0; i < scene.size(); ++i) {
    rotated.position_m[i] = orbit.centre_m + rotation * (scene.position_m[i] - orbit.centre_m);
    rotated.covariance_m2[i] = rotation * scene.covariance_m2[i] * rotation.transpose();
  }
  const Image moved_camera = rasterize(scene, orbit_camera(orbit, frame, 96, 72), {});
  const Image moved_scene = rasterize(rotated, orbit_camera(orbit, 0, 96, 72), {});
  float worst = 0, total = 0;
  for (std::size_t k = 0; k < moved_camera.rgb.size(); ++k) {
    worst = std::max(worst, std::abs(moved_camera.rgb[k] - moved_scene.rgb[k]));
    total += moved_camera.rgb[k];
  }
  std::cout << "orbit frame vs rotated scene: max difference " << worst << "\n";
  EXPECT_LE(worst, 1e-4f);
  EXPECT_GT(total, 100.0f);  // the scene is in view
}

}  // namespace
}  // namespace gsph::render
