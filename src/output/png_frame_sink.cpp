// PNG frames and the ffmpeg video of a run (see png_frame_sink.h).
#include "output/png_frame_sink.h"


#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "core/errors.h"
#include "io/atomic_file.h"
#include "io/run_archive.h"
#include "render/png_image.h"
#include "render/rasterizer.h"

extern char** environ;

namespace gsph::output {

PngFrameSink::PngFrameSink(render::RenderSettings settings, std::string case_directory, std::string ffmpeg)
    : settings_(std::move(settings)), case_directory_(std::move(case_directory)), ffmpeg_(std::move(ffmpeg)) {}

void PngFrameSink::set_fidelity_fluid(const render::FluidVolumeField& field, double particle_radius_m) {
  fidelity_field_ = field;
  fidelity_particle_radius_m_ = particle_radius_m;
}

const std::string& fidelity_csv_header() {
  static const std::string header =
      "png_frame,step,time_s,width_px,height_px,covered_px,fluid_px,both_px,iou,covered_outside_fraction,"
      "fluid_uncovered_fraction,axis_ratio_ge_3_9_fraction,axis_ratio_ge_2_fraction,"
      "median_largest_axis_over_r";
  return header;
}

std::string fidelity_csv_row(int png_index, const sim::FrameInfo& frame, const render::FrameFidelity& f) {
  char line[512];
  std::snprintf(line, sizeof line, "%d,%ld,%.17g,%d,%d,%zu,%zu,%zu,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g",
                png_index, frame.step, frame.time_s, f.width_px, f.height_px, f.masks.covered_px, f.masks.fluid_px, f.masks.both_px,
                f.masks.iou, f.masks.covered_outside_fraction, f.masks.fluid_uncovered_fraction,
                f.shapes.ratio_at_least_3_9_fraction, f.shapes.ratio_at_least_2_fraction,
                f.shapes.median_largest_axis_over_r);
  return line;
}

namespace {
std::string frame_file(const std::string& frames_dir, int index) {
  char name[32];
  std::snprintf(name, sizeof name, "%04d.png", index);
  return (std::filesystem::path(frames_dir) / name).string();
}
}  // namespace

render::OrbitCameraSettings orbit_fitted_to_box(const render::RenderSettings& settings, const Vec3& lo_m,
                                                const Vec3& hi_m) {
  std::vector<Vec3> corners;
  for (int k = 0; k < 8; ++k)
    corners.emplace_back(k & 1 ? hi_m.x() : lo_m.x(), k & 2 ? hi_m.y() : lo_m.y(), k & 4 ? hi_m.z() : lo_m.z());
  return render::fit_orbit_to_points(settings.camera.orbit, corners, settings.width_px, settings.height_px);
}

bool PngFrameSink::renders(const sim::FrameInfo& frame) const {
  return frame.last || !last_step_ || frame.step >= *last_step_ + settings_.frame_interval_steps;
}

void PngFrameSink::fit_orbit_to(const std::vector<Vec3>& first_frame_positions_m) {
  settings_.camera.orbit = render::fit_orbit_to_points(settings_.camera.orbit, first_frame_positions_m,
                                                       settings_.width_px, settings_.height_px);
}

void PngFrameSink::begin(const sim::RunInfo& info) {
  GSPH_CHECK(settings_.camera.kind != render::CameraKind::orbit ||
                 settings_.camera.fit_orbit != render::OrbitFit::container,
             "fit_orbit = container is resolved before the sink (orbit_fitted_to_box)");
  run_dir_ = info.run_dir.empty() ? "." : info.run_dir;
  frames_dir_ = (std::filesystem::path(run_dir_) / "frames").string();
  std::error_code error;
  std::filesystem::create_directories(frames_dir_, error);
  if (error) throw InputError(frames_dir_ + ": cannot create the frames directory: " + error.message());
  if (info.resume_step < 0) return;
  // A resumed run: the PNGs of the frames before the checkpoint, by the rule that rendered them.
  for (const sim::FrameInfo& frame : info.resumed_frames) {
    if (!renders(frame)) continue;
    last_step_ = frame.step;
    frame_paths_.push_back(frame_file(frames_dir_, int(frame_paths_.size())));
    frame_times_s_.push_back(frame.time_s);
  }
  // One rendered after the checkpoint (a run killed between its PNG and its archive frame) is
  // rendered again under its number.
  if (settings_.camera.kind == render::CameraKind::orbit &&
      settings_.camera.fit_orbit == render::OrbitFit::first_frame && !frame_paths_.empty())
    fit_orbit_to(io::read_frame(run_dir_ + "/run.h5", 0).position_m);
  if (settings_.fidelity.enabled) {
    // The rows of the PNGs before the checkpoint, as the interrupted run wrote them.
    std::ifstream in(std::filesystem::path(run_dir_) / "fidelity.csv");
    std::string line;
    std::getline(in, line);  // header
    while (fidelity_rows_.size() < frame_paths_.size() && std::getline(in, line)) fidelity_rows_.push_back(line);
    if (fidelity_rows_.size() != frame_paths_.size())
      throw InputError(run_dir_ + "/fidelity.csv", "--resume",
                       "a row for each of the " + std::to_string(frame_paths_.size()) + " PNG frames before the checkpoint",
                       std::to_string(fidelity_rows_.size()) + " rows");
  }
}

void PngFrameSink::write_frame(const sim::FrameInfo& frame, const ParticleSet& fluid,
                               const sph::BoundaryParticles* /*boundary: not drawn*/) {
  if (!renders(frame)) return;
  last_step_ = frame.step;
  const int index = int(frame_paths_.size());
  if (index == 0 && settings_.camera.kind == render::CameraKind::orbit &&
      settings_.camera.fit_orbit == render::OrbitFit::first_frame)
    fit_orbit_to(fluid.position_m);
  const render::Camera camera =
      render::camera_for_frame(settings_.camera, settings_.width_px, settings_.height_px, index, case_directory_);
  const render::Image image = render::rasterize(fluid, camera, render::rasterize_settings(settings_));
  const std::string path = frame_file(frames_dir_, index);
  render::write_png(path, image, settings_.alpha_channel);
  frame_paths_.push_back(path);
  frame_times_s_.push_back(frame.time_s);
  if (settings_.fidelity.enabled) {
    GSPH_CHECK(fidelity_particle_radius_m_ > 0, "set_fidelity_fluid before the first frame");
    render::FluidVolumeField field = fidelity_field_;
    field.level = settings_.fidelity.surface_level;
    const render::FrameFidelity fidelity = render::measure_fidelity(
        fluid, camera, image, field, settings_.fidelity.coverage_threshold, fidelity_particle_radius_m_);
    fidelity_rows_.push_back(fidelity_csv_row(index, frame, fidelity));
    std::string csv = fidelity_csv_header() + "\n";
    for (const std::string& row : fidelity_rows_) csv += row + "\n";
    io::write_file_atomically((std::filesystem::path(run_dir_) / "fidelity.csv").string(), csv);
  }
}

void PngFrameSink::finish(const sim::RunRecord& /*record*/) {
  if (!settings_.video) return;
  if (frame_paths_.size() < 2) {
    video_note_ = "no frames.mp4: fewer than two frames were rendered";
  } else {
    // The simulation's frame rate: rendered frames per simulated second.
    const double span_s = frame_times_s_.back() - frame_times_s_.front();
    const double frames_per_s = span_s > 0 ? double(frame_times_s_.size() - 1) / span_s : 25.0;
    const std::string video = (std::filesystem::path(run_dir_) / "frames.mp4").string();
    const std::string failure = encode_video(ffmpeg_, frames_dir_, frames_per_s, video);
    video_note_ = failure.empty() ? video : failure;
  }
  std::fprintf(stderr, "frames: %zu PNG in %s; %s\n", frame_paths_.size(), frames_dir_.c_str(), video_note_.c_str());
}

std::string encode_video(const std::string& ffmpeg, const std::string& frames_dir, double frames_per_s,
                         const std::string& video_path) {
  const std::string temporary = io::temporary_path_for(video_path) + ".mp4";  // ffmpeg picks the muxer by suffix
  const std::string rate = std::to_string(frames_per_s);
  const std::string pattern = (std::filesystem::path(frames_dir) / "%04d.png").string();
  std::vector<std::string> args = {ffmpeg, "-y", "-loglevel", "error", "-framerate", rate, "-i", pattern,
                                   "-vf", "pad=ceil(iw/2)*2:ceil(ih/2)*2", "-c:v", "libx264",
                                   "-pix_fmt", "yuv420p", temporary};
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_t pid = 0;
  const int spawned = posix_spawnp(&pid, ffmpeg.c_str(), nullptr, nullptr, argv.data(), environ);
  if (spawned != 0)
    return "no frames.mp4: " + ffmpeg + " is not installed (" + std::string(std::strerror(spawned)) +
           "); the frames are the PNGs";
  int status = 0;
  while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    std::filesystem::remove(temporary);
    return "no frames.mp4: " + ffmpeg + " failed (status " + std::to_string(status) + "); the frames are the PNGs";
  }
  io::commit_temporary(temporary, video_path);
  return "";
}

}  // namespace gsph::output
