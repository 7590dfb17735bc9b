// Pins render/render_settings.h: the "render" case section reads its keys, rejects unknown ones
// with the allowed list, and writes back what it read.
#include "render/render_settings.h"

#include <gtest/gtest.h>

#include <fstream>

#include "io/case_reader.h"

namespace gsph::render {
namespace {

TEST(RenderSettings, ReadsAndWritesTheRenderSection) {
  const nlohmann::json json = nlohmann::json::parse(R"({
    "enabled": true, "width_px": 320, "height_px": 240, "background": [1, 1, 1],
    "frame_interval_steps": 5,
    "camera": {"kind": "orbit", "orbit": {"radius_m": 2, "azimuth_step_deg": 3}},
    "color_correction": {"mode": "tint_gamma", "tint": [0.1, 0.3, 1.0], "gamma": 1.8}})");
  RenderSettings settings;
  io::read_settings(json, "case.json", "render", settings);
  EXPECT_TRUE(settings.enabled);
  EXPECT_EQ(settings.width_px, 320);
  EXPECT_EQ(settings.camera.orbit.radius_m, 2);
  EXPECT_EQ(settings.color_correction.mode, ColorCorrectionMode::tint_gamma);
  EXPECT_EQ(settings.color_correction.gamma, 1.8);
  RenderSettings again;
  io::read_settings(io::write_settings(settings), "written", "render", again);
  EXPECT_EQ(io::write_settings(again), io::write_settings(settings));
}

TEST(RenderSettings, UnknownKeyAndBadValueAreInputErrors) {
  RenderSettings settings;
  try {
    io::read_settings(nlohmann::json::parse(R"({"camera": {"orbit": {"radius": 2}}})"), "case.json",
                      "render", settings);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("radius_m"), std::string::npos) << e.what();  // allowed keys listed
  }
  EXPECT_THROW(io::read_settings(nlohmann::json::parse(R"({"width_px": 0})"), "case.json", "render", settings),
               InputError);
  EXPECT_THROW(io::read_settings(nlohmann::json::parse(R"({"color_correction": {"mode": "sepia"}})"),
                                 "case.json", "render", settings),
               InputError);
}

TEST(RenderSettings, NerfSyntheticCameraNeedsItsFile) {
  CameraSettings camera;
  camera.kind = CameraKind::nerf_synthetic;
  EXPECT_THROW(camera_for_frame(camera, 64, 64, 0, ""), InputError);
}

TEST(RenderSettings, FrameIndexOutsideTheFileIsAnInputError) {
  // The file has frames 0 and 1; -1 (from --frame, which bypasses the case reader) and 2 are refused.
  const std::string path = std::string(GSPH_BINARY_DIR) + "/transforms_two_frames.json";
  const char* rigid = "[[1,0,0,0],[0,0,-1,-4],[0,1,0,0],[0,0,0,1]]";
  std::ofstream(path) << "{\"camera_angle_x\": 0.69, \"frames\": [{\"transform_matrix\": " << rigid
                      << "}, {\"transform_matrix\": " << rigid << "}]}";
  CameraSettings camera;
  camera.kind = CameraKind::nerf_synthetic;
  camera.transforms_file = path;
  camera.transforms_frame = 1;
  EXPECT_NO_THROW(camera_for_frame(camera, 64, 64, 0, ""));
  for (int frame : {-1, 2}) {
    camera.transforms_frame = frame;
    try {
      camera_for_frame(camera, 64, 64, 0, "");
      ADD_FAILURE() << "frame " << frame << " accepted";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("a frame index in 0 .. 1"), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace gsph::render
