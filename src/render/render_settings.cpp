// Cameras and rasteriser settings from the case file's "render" section (see render_settings.h).
#include "render/render_settings.h"

#include <filesystem>
#include <sstream>

#include "core/errors.h"

namespace gsph::render {

Camera camera_for_frame(const CameraSettings& camera, int width_px, int height_px, int frame_index,
                        const std::string& case_directory) {
  if (camera.kind == CameraKind::orbit) return orbit_camera(camera.orbit, frame_index, width_px, height_px);
  if (camera.transforms_file.empty())
    throw InputError("", "render.camera.transforms_file", "a path to a transforms_*.json file",
                     "an empty string (required when kind = nerf_synthetic)");
  std::filesystem::path path(camera.transforms_file);
  if (path.is_relative() && !case_directory.empty()) path = std::filesystem::path(case_directory) / path;
  const NerfSyntheticCameras cameras = read_nerf_synthetic_cameras(path.string());
  // --frame reaches here without the case reader's range check: a negative index too.
  if (camera.transforms_frame < 0 || camera.transforms_frame >= int(cameras.frames.size()))
    throw InputError(path.string(), "render.camera.transforms_frame",
                     "a frame index in 0 .. " + std::to_string(cameras.frames.size() - 1),
                     std::to_string(camera.transforms_frame));
  return camera_from_opengl_camera_to_world(cameras.frames[camera.transforms_frame].transform_matrix,
                                            cameras.camera_angle_x_rad, width_px, height_px);
}

bool usable_up_vector(const Vec3& up) { return up.allFinite() && up.norm() >= 1e-6; }

void require_usable_camera(const CameraSettings& camera, const std::string& file,
                           const std::string& key_prefix) {
  const Vec3& up = camera.orbit.up;
  if (usable_up_vector(up)) return;
  std::ostringstream found;
  found << "[" << up.x() << ", " << up.y() << ", " << up.z() << "]";
  throw InputError(file, key_prefix + ".orbit.up", "a non-zero vector (length at least 1e-6)",
                   found.str());
}

RasterizeSettings rasterize_settings(const RenderSettings& settings) {
  RasterizeSettings rasterize;
  rasterize.background = settings.background.cast<float>();
  rasterize.color_correction = settings.color_correction;
  return rasterize;
}

}  // namespace gsph::render
