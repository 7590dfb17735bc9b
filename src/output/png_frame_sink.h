// The renderer as a frame sink of `gsph run`: every render.frame_interval_steps steps (checked at
// the run's output frames) and at the run's last frame it rasterises the fluid's Gaussians into
// DIR/frames/NNNN.png, and at the end assembles DIR/frames.mp4 with ffmpeg at the simulation's
// frame rate when ffmpeg is installed. A resumed run numbers on as the uninterrupted run does.
// With render.fidelity.enabled each PNG frame is also measured (render/fidelity.h) into
// DIR/fidelity.csv, one row per PNG.
#pragma once
#include <optional>
#include <string>
#include <vector>

#include "render/render_settings.h"
#include "sim/frame_sink.h"

namespace gsph::output {

class PngFrameSink : public sim::FrameSink {
 public:
  // `case_directory` resolves a relative NeRF-Synthetic transforms_file. `ffmpeg` is the program
  // looked up on PATH for the video (tests pass a name that does not exist to get the note).
  // camera.fit_orbit = container must be resolved first (orbit_fitted_to_box).
  PngFrameSink(render::RenderSettings settings, std::string case_directory,
               std::string ffmpeg = "ffmpeg");

  void begin(const sim::RunInfo& info) override;
  // Renders when frame.step >= the step of the last PNG + frame_interval_steps, at frame 0 and at
  // the last frame. A resumed run replays this rule over RunInfo::resumed_frames and fits a
  // first_frame orbit to the archive's frame 0.
  const char* name() const override { return "png"; }
  // The fluid's constants the fidelity measure needs (render.fidelity.enabled); set before begin().
  void set_fidelity_fluid(const render::FluidVolumeField& field, double particle_radius_m);
  void write_frame(const sim::FrameInfo& frame, const ParticleSet& fluid,
                   const sph::BoundaryParticles* boundary) override;
  void finish(const sim::RunRecord& record) override;

  // What finish() did about the video: the path of frames.mp4, or a note why there is none.
  const std::string& video_note() const { return video_note_; }
  const std::vector<std::string>& written_frames() const { return frame_paths_; }

 private:
  render::RenderSettings settings_;
  std::string case_directory_;
  std::string ffmpeg_;
  std::string frames_dir_;
  std::string run_dir_;
  bool renders(const sim::FrameInfo& frame) const;
  void fit_orbit_to(const std::vector<Vec3>& first_frame_positions_m);

  std::optional<long> last_step_;
  std::vector<std::string> frame_paths_;
  std::vector<double> frame_times_s_;
  std::string video_note_;
  render::FluidVolumeField fidelity_field_;
  double fidelity_particle_radius_m_ = 0;
  std::vector<std::string> fidelity_rows_;  // fidelity.csv without its header, one per PNG
};

// The header line of fidelity.csv (without newline) and one row.
const std::string& fidelity_csv_header();
std::string fidelity_csv_row(int png_index, const sim::FrameInfo& frame, const render::FrameFidelity& f);

// The orbit with centre and radius such that the box [lo, hi] is in view
// (render.camera.fit_orbit = "container").
render::OrbitCameraSettings orbit_fitted_to_box(const render::RenderSettings& settings, const Vec3& lo_m,
                                                const Vec3& hi_m);

// Runs `ffmpeg` to encode DIR/frames/%04d.png at `frames_per_s` into `video_path` (H.264,
// yuv420p, even size), via a temporary name and rename. Returns "" on success, else a note (ffmpeg
// not found, or its exit status).
std::string encode_video(const std::string& ffmpeg, const std::string& frames_dir, double frames_per_s,
                         const std::string& video_path);

}  // namespace gsph::output
