// The "render" section of a case file: camera, image size, background, alpha channel, colour
// correction and how often `gsph run` writes a frame; and the camera it gives for a frame.
#pragma once
#include <string>

#include "core/settings_fields.h"
#include "render/camera.h"
#include "render/color_correction.h"
#include "render/fidelity.h"
#include "render/rasterizer.h"

namespace gsph::render {

enum class CameraKind { orbit, nerf_synthetic };

// Where an orbit camera takes centre_m and radius_m from (fit_orbit_to_points) instead of its
// "orbit" section: none; first_frame: the first frame's particles (what moves out of them later
// leaves the view); container: the case's box, so the whole run stays in view.
enum class OrbitFit { none, first_frame, container };

struct CameraSettings {
  CameraKind kind = CameraKind::orbit;
  OrbitCameraSettings orbit;
  // NeRF-Synthetic transforms_*.json (a 3DGS training camera); relative paths are taken from the
  // directory of the case file. Used when kind = nerf_synthetic.
  std::string transforms_file;
  int transforms_frame = 0;  // index into its "frames"
  OrbitFit fit_orbit = OrbitFit::none;  // orbit only
};

template <class V>
void visit_fields(V& v, CameraSettings& s) {
  v.choice("kind", s.kind, {{"orbit", CameraKind::orbit}, {"nerf_synthetic", CameraKind::nerf_synthetic}},
           "orbit camera, or a camera of a NeRF-Synthetic transforms file");
  v.section("orbit", s.orbit);
  v.text("transforms_file", s.transforms_file, "NeRF-Synthetic transforms_*.json");
  v.integer("transforms_frame", s.transforms_frame, Range::non_negative(), "frame index");
  v.choice("fit_orbit", s.fit_orbit,
           {{"none", OrbitFit::none}, {"first_frame", OrbitFit::first_frame},
            {"container", OrbitFit::container}},
           "orbit centre and radius from: none (the orbit keys) | first_frame (its particles) | "
           "container (the box: the whole run in view)");
}

struct RenderSettings {
  bool enabled = false;           // write frames during `gsph run`; off: rendering costs time
  int width_px = 800;             // px; NeRF-Synthetic images are 800 x 800
  int height_px = 800;            // px
  Vec3 background = Vec3(0, 0, 0);  // display RGB in [0, 1]; 3DGS renders on black by default
  bool alpha_channel = false;     // RGBA PNG with alpha = 1 - transmittance
  int frame_interval_steps = 10;  // steps per frame; dt = 1e-3 s (paper) gives 100 frames/s
  bool video = true;              // frames.mp4 via ffmpeg at the end, when ffmpeg is installed
  CameraSettings camera;
  ColorCorrectionSettings color_correction;  // raw SH by default; the paper corrects per scene
  FidelitySettings fidelity;  // fidelity.csv: each PNG frame's coverage against the SPH surface
};

template <class V>
void visit_fields(V& v, RenderSettings& s) {
  v.boolean("enabled", s.enabled, "write frames/NNNN.png during the run");
  v.integer("width_px", s.width_px, Range::closed(1, 16384), "px");
  v.integer("height_px", s.height_px, Range::closed(1, 16384), "px");
  v.vec3("background", s.background, Range::closed(0, 1), "display RGB");
  v.boolean("alpha_channel", s.alpha_channel, "write RGBA");
  v.integer("frame_interval_steps", s.frame_interval_steps, Range::closed(1, 1e9), "steps");
  v.boolean("video", s.video, "assemble frames.mp4 with ffmpeg when it is installed");
  v.section("camera", s.camera);
  v.section("color_correction", s.color_correction);
  v.section("fidelity", s.fidelity);
}

// An up vector the orbit camera can normalise: finite and of length at least 1e-6 (a shorter one,
// down to zero, has no direction, and the camera would render a blank frame).
bool usable_up_vector(const Vec3& up);
// InputError naming `file` and "<key_prefix>.orbit.up" when the orbit's up vector is not usable
// (the per-component range of visit_fields cannot refuse [0, 0, 0]).
void require_usable_camera(const CameraSettings& camera, const std::string& file,
                           const std::string& key_prefix);

// The camera of frame `frame_index` (orbit: azimuth advanced by the step per frame; NeRF-Synthetic:
// the chosen frame, the same for every frame index). `case_directory` resolves a relative
// transforms_file. InputError if the transforms file is unreadable or the frame index too large.
Camera camera_for_frame(const CameraSettings& camera, int width_px, int height_px, int frame_index,
                        const std::string& case_directory);

RasterizeSettings rasterize_settings(const RenderSettings& settings);

}  // namespace gsph::render
