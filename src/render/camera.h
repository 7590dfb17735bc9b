// Pinhole cameras for the Gaussian rasteriser: the camera frame is the 3DGS/COLMAP one (x right,
// y down, z forward, principal point at the image centre); builders from a NeRF-Synthetic
// transforms_*.json (Blender/OpenGL camera-to-world), from look-at, and from an orbit.
#pragma once
#include <Eigen/Dense>
#include <string>
#include <string_view>
#include <vector>

#include "core/settings_fields.h"
#include "core/types.h"

namespace gsph::render {

struct Camera {
  // x_camera = rotation * x_world + translation. Rows of `rotation`: the camera's right, down and
  // forward axes in world coordinates.
  Mat3 world_to_camera_rotation = Mat3::Identity();
  Vec3 world_to_camera_translation = Vec3::Zero();
  int width_px = 800;
  int height_px = 800;
  double focal_x_px = 800;
  double focal_y_px = 800;

  Vec3 position_m() const { return -world_to_camera_rotation.transpose() * world_to_camera_translation; }
  double tan_half_fov_x() const { return 0.5 * width_px / focal_x_px; }
  double tan_half_fov_y() const { return 0.5 * height_px / focal_y_px; }
};

// Continuous image coordinates of a world point, pixel (i, j) covering [i, i+1) x [j, j+1) and row
// 0 at the top: u = fx x/z + W/2, v = fy y/z + H/2 in the camera frame (z > 0 in front).
Eigen::Vector2d project_to_image(const Camera& camera, const Vec3& world_point_m);

// A camera whose frame is given by a 4x4 camera-to-world matrix in the Blender/OpenGL convention
// (camera x right, y up, looking along -z), as NeRF-Synthetic's transform_matrix; horizontal field
// of view `camera_angle_x_rad`; square pixels (fy = fx, as 3DGS reads these files).
Camera camera_from_opengl_camera_to_world(const Eigen::Matrix4d& camera_to_world,
                                          double camera_angle_x_rad, int width_px, int height_px);

// A camera at `eye` looking at `target`; `up` is the world direction that appears upward in the
// image (it must not be parallel to the view direction). Horizontal field of view `fov_x_rad`.
Camera look_at_camera(const Vec3& eye_m, const Vec3& target_m, const Vec3& up, double fov_x_rad,
                      int width_px, int height_px);

struct NerfSyntheticFrame {
  std::string file_path;  // as written in the file ("./train/r_0"), not resolved
  Eigen::Matrix4d transform_matrix;
};
struct NerfSyntheticCameras {
  double camera_angle_x_rad = 0;
  std::vector<NerfSyntheticFrame> frames;
};

// Reads a NeRF-Synthetic transforms_*.json (keys "camera_angle_x" and "frames"[i].
// "transform_matrix" 4x4 row-major; other keys are ignored, as those files carry extra ones).
// InputError naming the file and key on a missing/malformed entry, or a transform_matrix that is
// not rigid (upper-left 3x3 a rotation, last row 0 0 0 1).
NerfSyntheticCameras read_nerf_synthetic_cameras(const std::string& path);
// The same from the file's text; `path` names it in messages.
NerfSyntheticCameras parse_nerf_synthetic_cameras(std::string_view text, const std::string& path);

// The orbit the paper's code moves its camera along: a camera at `radius_m` from `centre_m`,
// looking at it, at azimuth (about `up`) and elevation (above the plane normal to `up`); every frame
// adds `azimuth_step_deg` to the azimuth. Azimuth 0 puts the camera on the first axis of the plane
// normal to `up` (world x projected onto it; world z if up is along x), 90 deg on the second
// (up x first), so for a z-up scene azimuth -90 deg is Blender's front view (camera at -y).
struct OrbitCameraSettings {
  Vec3 centre_m = Vec3::Zero();     // m, the point looked at
  Vec3 up = Vec3(0, 0, 1);          // world up of the scene (NeRF-Synthetic/Blender scenes: +z)
  double azimuth_deg = -90;         // deg; -90 = front view of a z-up scene
  double elevation_deg = 20;        // deg above the horizontal plane; a three-quarter view
  double radius_m = 4;              // m; NeRF-Synthetic cameras sit about 4 units from the origin
  double fov_x_deg = 39.6;          // deg; NeRF-Synthetic's camera_angle_x = 0.6911 rad
  double azimuth_step_deg = 0;      // deg per frame; 0 = a fixed camera
};

template <class V>
void visit_fields(V& v, OrbitCameraSettings& s) {
  v.vec3("centre_m", s.centre_m, Range::any(), "m");
  v.vec3("up", s.up, Range::closed(-1, 1), "unit vector (normalised on use)");
  v.number("azimuth_deg", s.azimuth_deg, Range::any(), "deg");
  v.number("elevation_deg", s.elevation_deg, Range::open(-90, 90), "deg");
  v.number("radius_m", s.radius_m, Range::positive(), "m");
  v.number("fov_x_deg", s.fov_x_deg, Range::open(0, 180), "deg");
  v.number("azimuth_step_deg", s.azimuth_step_deg, Range::any(), "deg per frame");
}

// The orbit camera of frame `frame_index` (azimuth + frame_index * azimuth_step_deg).
Camera orbit_camera(const OrbitCameraSettings& orbit, int frame_index, int width_px, int height_px);

// `orbit` with centre_m at the centre of the points' bounding box and radius_m such that the
// sphere around it holding every point fills the narrower field of view with `margin` (0.1 = 10 %)
// to spare. Empty `points_m` leaves `orbit` unchanged.
OrbitCameraSettings fit_orbit_to_points(OrbitCameraSettings orbit, const std::vector<Vec3>& points_m,
                                        int width_px, int height_px, double margin = 0.1);

}  // namespace gsph::render
