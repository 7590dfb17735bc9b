// Fuzz target of the NeRF-Synthetic transforms_*.json reader: any text gives cameras or a
// gsph::InputError; a crash, a sanitizer report or another exception is a finding.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "core/errors.h"
#include "render/camera.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    const gsph::render::NerfSyntheticCameras cameras = gsph::render::parse_nerf_synthetic_cameras(
        std::string_view(reinterpret_cast<const char*>(data), size), "fuzz.json");
    // Accepted frames must give a camera with finite pose and focal length.
    for (const gsph::render::NerfSyntheticFrame& frame : cameras.frames) {
      const gsph::render::Camera camera = gsph::render::camera_from_opengl_camera_to_world(
          frame.transform_matrix, cameras.camera_angle_x_rad, 64, 48);
      if (!camera.world_to_camera_rotation.allFinite() || !camera.world_to_camera_translation.allFinite() ||
          !std::isfinite(camera.focal_x_px))
        __builtin_trap();
    }
  } catch (const gsph::InputError&) {
  }
  return 0;
}
