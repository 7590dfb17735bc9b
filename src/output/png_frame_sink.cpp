// PNG frames and the ffmpeg video of a run (see png_frame_sink.h).
#include "output/png_frame_sink.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>

#include "core/errors.h"
#include "io/atomic_file.h"
#include "render/png_image.h"
#include "render/rasterizer.h"

extern char** environ;

namespace gsph::output {

PngFrameSink::PngFrameSink(render::RenderSettings settings, std::string case_directory, std::string ffmpeg)
    : settings_(std::move(settings)), case_directory_(std::move(case_directory)), ffmpeg_(std::move(ffmpeg)) {}

void PngFrameSink::begin(const sim::RunInfo& info) {
  run_dir_ = info.run_dir.empty() ? "." : info.run_dir;
  frames_dir_ = (std::filesystem::path(run_dir_) / "frames").string();
  std::error_code error;
  std::filesystem::create_directories(frames_dir_, error);
  if (error) throw InputError(frames_dir_ + ": cannot create the frames directory: " + error.message());
  if (info.resume_step >= 0) {
    // A resumed run keeps the PNGs rendered before its checkpoint and numbers on after them;
    // their times are unknown here, so the video's frame rate comes from the new frames.
    for (const auto& entry : std::filesystem::directory_iterator(frames_dir_))
      if (entry.path().extension() == ".png") frame_paths_.push_back(entry.path().string());
    std::sort(frame_paths_.begin(), frame_paths_.end());
    frame_times_s_.assign(frame_paths_.size(), std::numeric_limits<double>::quiet_NaN());
    last_step_ = info.resume_step;
  }
}

void PngFrameSink::write_frame(const sim::FrameInfo& frame, const ParticleSet& fluid,
                               const sph::BoundaryParticles* /*boundary: not drawn*/) {
  if (last_step_ && frame.step < *last_step_ + settings_.frame_interval_steps) return;
  last_step_ = frame.step;
  const int index = int(frame_paths_.size());
  if (index == 0 && settings_.camera.fit_orbit_to_scene && settings_.camera.kind == render::CameraKind::orbit)
    settings_.camera.orbit = render::fit_orbit_to_points(settings_.camera.orbit, fluid.position_m,
                                                         settings_.width_px, settings_.height_px);
  const render::Camera camera =
      render::camera_for_frame(settings_.camera, settings_.width_px, settings_.height_px, index, case_directory_);
  const render::Image image = render::rasterize(fluid, camera, render::rasterize_settings(settings_));
  char name[32];
  std::snprintf(name, sizeof name, "%04d.png", index);
  const std::string path = (std::filesystem::path(frames_dir_) / name).string();
  render::write_png(path, image, settings_.alpha_channel);
  frame_paths_.push_back(path);
  frame_times_s_.push_back(frame.time_s);
}

void PngFrameSink::finish(const sim::RunRecord& /*record*/) {
  if (!settings_.video) return;
  if (frame_paths_.size() < 2) {
    video_note_ = "no frames.mp4: fewer than two frames were rendered";
  } else {
    // The simulation's frame rate: rendered frames per simulated second.
    std::vector<double> known;
    for (double t : frame_times_s_)
      if (std::isfinite(t)) known.push_back(t);
    const double span_s = known.size() > 1 ? known.back() - known.front() : 0;
    const double frames_per_s = span_s > 0 ? double(known.size() - 1) / span_s : 25.0;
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
