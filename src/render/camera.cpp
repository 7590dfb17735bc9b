// Camera builders: NeRF-Synthetic transforms, look-at and orbit (see camera.h for conventions).
#include "render/camera.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <numbers>
#include <sstream>

#include "core/errors.h"

namespace gsph::render {

Eigen::Vector2d project_to_image(const Camera& camera, const Vec3& world_point_m) {
  const Vec3 p = camera.world_to_camera_rotation * world_point_m + camera.world_to_camera_translation;
  return {camera.focal_x_px * p.x() / p.z() + 0.5 * camera.width_px,
          camera.focal_y_px * p.y() / p.z() + 0.5 * camera.height_px};
}

Camera camera_from_opengl_camera_to_world(const Eigen::Matrix4d& camera_to_world,
                                          double camera_angle_x_rad, int width_px, int height_px) {
  // OpenGL camera axes (right, up, backward) -> ours (right, down, forward): flip y and z columns,
  // as 3DGS's readCamerasFromTransforms does before inverting.
  Mat3 rotation_c2w = camera_to_world.topLeftCorner<3, 3>();
  rotation_c2w.col(1) *= -1;
  rotation_c2w.col(2) *= -1;
  const Vec3 eye = camera_to_world.topRightCorner<3, 1>();
  Camera camera;
  camera.world_to_camera_rotation = rotation_c2w.transpose();
  camera.world_to_camera_translation = -camera.world_to_camera_rotation * eye;
  camera.width_px = width_px;
  camera.height_px = height_px;
  camera.focal_x_px = 0.5 * width_px / std::tan(0.5 * camera_angle_x_rad);
  camera.focal_y_px = camera.focal_x_px;
  return camera;
}

Camera look_at_camera(const Vec3& eye_m, const Vec3& target_m, const Vec3& up, double fov_x_rad,
                      int width_px, int height_px) {
  const Vec3 forward = (target_m - eye_m).normalized();
  const Vec3 right = forward.cross(up).normalized();
  GSPH_CHECK(right.allFinite(), "look-at: up must not be parallel to the view direction");
  const Vec3 down = forward.cross(right);
  Camera camera;
  camera.world_to_camera_rotation.row(0) = right.transpose();
  camera.world_to_camera_rotation.row(1) = down.transpose();
  camera.world_to_camera_rotation.row(2) = forward.transpose();
  camera.world_to_camera_translation = -camera.world_to_camera_rotation * eye_m;
  camera.width_px = width_px;
  camera.height_px = height_px;
  camera.focal_x_px = 0.5 * width_px / std::tan(0.5 * fov_x_rad);
  camera.focal_y_px = camera.focal_x_px;
  return camera;
}

namespace {
const nlohmann::json& require(const nlohmann::json& object, const char* key, const std::string& file,
                              const std::string& path, const char* expected) {
  const auto it = object.find(key);
  if (it == object.end()) throw InputError(file, path + key, expected, "nothing (missing key)");
  return *it;
}
// The camera code inverts camera-to-world by transposing its rotation, so a scaled, sheared,
// mirrored or singular matrix would give a silently wrong view: refuse it. Blender writes
// matrix_world from float32, so a genuine rotation is orthonormal to ~1e-7; 1e-4 accepts any such
// file and still rejects a scale of 1.0001.
void require_rigid_camera_to_world(const Eigen::Matrix4d& m, const std::string& file,
                                   const std::string& key) {
  const Eigen::RowVector4d last_row = m.row(3);
  if ((last_row - Eigen::RowVector4d(0, 0, 0, 1)).cwiseAbs().maxCoeff() > 1e-6) {
    std::ostringstream found;
    found << "last row " << last_row;
    throw InputError(file, key, "a rigid transform with last row 0 0 0 1", found.str());
  }
  const Mat3 r = m.topLeftCorner<3, 3>();
  const double orthonormality_error = (r.transpose() * r - Mat3::Identity()).cwiseAbs().maxCoeff();
  const double det = r.determinant();
  if (orthonormality_error > 1e-4 || det < 0) {
    std::ostringstream found;
    found << "a 3x3 part with det " << det << " and max |R^T R - I| " << orthonormality_error
          << (det == 0 ? " (singular)" : "");
    throw InputError(file, key, "a rotation in the upper-left 3x3 (orthonormal, det +1)", found.str());
  }
}

}  // namespace

NerfSyntheticCameras read_nerf_synthetic_cameras(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot open the file");
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  return parse_nerf_synthetic_cameras(text, path);
}

NerfSyntheticCameras parse_nerf_synthetic_cameras(std::string_view text, const std::string& path) {
  nlohmann::json root;
  try {
    root = nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception& e) {
    // parse_error, and out_of_range for a number beyond double (1e999)
    throw InputError(path + ": not valid JSON: " + e.what());
  }
  if (!root.is_object()) throw InputError(path, "", "a JSON object", root.dump().substr(0, 60));
  NerfSyntheticCameras cameras;
  const nlohmann::json& angle = require(root, "camera_angle_x", path, "", "a number in (0, pi)");
  if (!angle.is_number() || !(angle.get<double>() > 0 && angle.get<double>() < std::numbers::pi))
    throw InputError(path, "camera_angle_x", "a number in (0, pi) (radians)", angle.dump());
  cameras.camera_angle_x_rad = angle.get<double>();
  const nlohmann::json& frames = require(root, "frames", path, "", "an array of frames");
  if (!frames.is_array() || frames.empty())
    throw InputError(path, "frames", "a non-empty array of frames", frames.dump().substr(0, 60));
  for (std::size_t k = 0; k < frames.size(); ++k) {
    const std::string frame_path = "frames[" + std::to_string(k) + "].";
    const nlohmann::json& frame = frames[k];
    if (!frame.is_object())
      throw InputError(path, "frames[" + std::to_string(k) + "]", "an object", frame.dump());
    const char* matrix_form = "a 4x4 array of numbers (camera-to-world, row-major)";
    const nlohmann::json& matrix = require(frame, "transform_matrix", path, frame_path, matrix_form);
    NerfSyntheticFrame parsed;
    bool well_formed = matrix.is_array() && matrix.size() == 4;
    for (int r = 0; well_formed && r < 4; ++r) {
      well_formed = matrix[r].is_array() && matrix[r].size() == 4;
      for (int c = 0; well_formed && c < 4; ++c) {
        well_formed = matrix[r][c].is_number() && std::isfinite(matrix[r][c].get<double>());
        if (well_formed) parsed.transform_matrix(r, c) = matrix[r][c].get<double>();
      }
    }
    if (!well_formed)
      throw InputError(path, frame_path + "transform_matrix", matrix_form,
                       matrix.dump().substr(0, 60));
    require_rigid_camera_to_world(parsed.transform_matrix, path, frame_path + "transform_matrix");
    const auto file_it = frame.find("file_path");
    if (file_it != frame.end() && file_it->is_string()) parsed.file_path = file_it->get<std::string>();
    cameras.frames.push_back(parsed);
  }
  return cameras;
}

Camera orbit_camera(const OrbitCameraSettings& orbit, int frame_index, int width_px, int height_px) {
  const Vec3 up = orbit.up.normalized();
  GSPH_CHECK(up.allFinite(), "orbit camera: up must be non-zero");
  // First in-plane axis: world x projected onto the plane normal to up, or world z if up is x.
  Vec3 first = Vec3::UnitX() - up.x() * up;
  if (first.norm() < 1e-6) first = Vec3::UnitZ() - up.z() * up;
  first.normalize();
  const Vec3 second = up.cross(first);
  const double degree = std::numbers::pi / 180;
  const double azimuth = (orbit.azimuth_deg + frame_index * orbit.azimuth_step_deg) * degree;
  const double elevation = orbit.elevation_deg * degree;
  const Vec3 offset = std::cos(elevation) * (std::cos(azimuth) * first + std::sin(azimuth) * second) +
                      std::sin(elevation) * up;
  return look_at_camera(orbit.centre_m + orbit.radius_m * offset, orbit.centre_m, up,
                        orbit.fov_x_deg * degree, width_px, height_px);
}

OrbitCameraSettings fit_orbit_to_points(OrbitCameraSettings orbit, const std::vector<Vec3>& points_m,
                                        int width_px, int height_px, double margin) {
  if (points_m.empty()) return orbit;
  Vec3 lo = points_m.front(), hi = points_m.front();
  for (const Vec3& p : points_m) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  orbit.centre_m = 0.5 * (lo + hi);
  double bounding_radius = 0;
  for (const Vec3& p : points_m) bounding_radius = std::max(bounding_radius, (p - orbit.centre_m).norm());
  // A sphere of radius R at distance d subtends half-angle asin(R/d): choose d so that it equals
  // the narrower half field of view.
  const double tan_half_x = std::tan(0.5 * orbit.fov_x_deg * std::numbers::pi / 180);
  const double tan_half_narrow = tan_half_x * std::min(1.0, double(height_px) / width_px);
  const double half_narrow = std::atan(tan_half_narrow);
  orbit.radius_m = (1 + margin) * std::max(bounding_radius, 1e-9) / std::sin(half_narrow);
  return orbit;
}

}  // namespace gsph::render
