// Pins what `gsph run` does with its run directory and its inputs (app/run_command.h,
// app/run_inputs.h, docs/design.md#run-directory): a directory belongs to one run (an existing one
// is refused unless --overwrite, which empties an earlier run's, or --resume), no input is deleted
// or overwritten however its path is spelled, a resumed run leaves the same files as the
// uninterrupted run, and the last state always gets a frame in every sink and a checkpoint.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <set>

#include "app/run_command.h"
#include "core/errors.h"
#include "core/interrupt.h"
#include "io/run_archive.h"

namespace gsph::app {
namespace {

namespace fs = std::filesystem;

const std::string kSmallDamBreak = std::string(GSPH_SOURCE_DIR) + "/cases/small_dam_break.json";

std::string scratch_dir(const std::string& name) {
  const fs::path dir = fs::path(GSPH_BINARY_DIR) / "test_output" / "run_command" / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir.string();
}

std::string read_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// The small dam break at r = 1 cm: 2e-3 s steps (the CFL step's cap), a frame every 5 steps, a
// PNG every 10 steps with the orbit fitted to the first frame, each measured into fidelity.csv.
RunCommandOptions short_run(const std::string& output_dir, double end_time_s = 0.05) {
  RunCommandOptions o;
  o.case_file = kSmallDamBreak;
  o.output_dir = output_dir;
  o.quiet = true;
  o.overrides = {"fluid.particle_radius_m=0.01", "time.end_time_s=" + std::to_string(end_time_s),
                 "output.frame_interval_steps=5", "render.enabled=true", "render.width_px=32",
                 "render.height_px=24", "render.frame_interval_steps=10",
                 "render.camera.fit_orbit=first_frame", "render.fidelity.enabled=true"};
  return o;
}

std::string input_error(const RunCommandOptions& options) {
  try {
    run_run(options);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

std::set<std::string> files_below(const std::string& dir) {
  std::set<std::string> files;
  for (const auto& entry : fs::recursive_directory_iterator(dir))
    if (entry.is_regular_file()) files.insert(fs::relative(entry.path(), dir).string());
  return files;
}

// summary.json without what depends on the wall clock.
nlohmann::json summary_without_times(const std::string& path) {
  nlohmann::json summary = nlohmann::json::parse(read_bytes(path));
  for (const char* key : {"wall_time_s", "particle_steps_per_s", "stage_wall_time_s", "output_wall_time_s"})
    summary.erase(key);
  return summary;
}

class RunCommand : public ::testing::Test {
 protected:
  void SetUp() override { clear_interrupt(); }
  void TearDown() override { clear_interrupt(); }
};

// Interrupted after its first step (the flag is up before the run starts) and resumed, a run
// leaves every file as the uninterrupted run does: the PNGs keep their numbers (frames every 5
// steps, PNGs every 10: the checkpoint at step 1 is no PNG step), the VTK frames their case name,
// the first-frame orbit its fit, the video its frame rate; summary.json differs in wall times only.
TEST_F(RunCommand, ResumedRunLeavesTheFilesOfTheUninterruptedRun) {
  const std::string dir = scratch_dir("resume");
  ASSERT_EQ(run_run(short_run(dir + "/whole")), 0);
  request_interrupt_for_testing(2);
  ASSERT_EQ(run_run(short_run(dir + "/split")), kInterruptedExitCode);
  clear_interrupt();
  ASSERT_EQ(io::read_archive_summary(dir + "/split/run.h5").checkpoint_step, 1);
  RunCommandOptions resume;
  resume.resume_dir = dir + "/split";
  resume.quiet = true;
  ASSERT_EQ(run_run(resume), 0);

  const std::set<std::string> whole = files_below(dir + "/whole");
  EXPECT_EQ(files_below(dir + "/split"), whole);
  EXPECT_TRUE(whole.count("frames/0003.png")) << "steps 0, 10, 20 and the last, 25";
  for (const std::string& file : whole) {
    if (file == "summary.json")
      EXPECT_EQ(summary_without_times(dir + "/split/" + file), summary_without_times(dir + "/whole/" + file));
    else
      EXPECT_TRUE(read_bytes(dir + "/split/" + file) == read_bytes(dir + "/whole/" + file)) << file;
  }
}

// A run ending between frames (25 steps, frames every 5, PNGs every 10) still writes its last
// state: a frame in every sink and the checkpoint of the last step.
TEST_F(RunCommand, LastStateHasAFrameInEverySinkAndACheckpoint) {
  const std::string dir = scratch_dir("last_state") + "/run";
  RunCommandOptions options = short_run(dir, 0.05);
  options.overrides.push_back("output.frame_interval_steps=10");
  options.overrides.push_back("render.camera.fit_orbit=container");
  ASSERT_EQ(run_run(options), 0);
  const io::ArchiveSummary archive = io::read_archive_summary(dir + "/run.h5");
  EXPECT_EQ(archive.frame_steps, (std::vector<long>{0, 10, 20, 25}));
  EXPECT_EQ(archive.checkpoint_step, 25);
  EXPECT_TRUE(fs::exists(dir + "/vtk/series_000003.vtp"));
  EXPECT_TRUE(fs::exists(dir + "/frames/0003.png"));
  EXPECT_FALSE(fs::exists(dir + "/frames/0004.png"));
  EXPECT_EQ(nlohmann::json::parse(read_bytes(dir + "/summary.json")).at("steps"), 25);
}

TEST_F(RunCommand, ExistingDirectoryIsRefusedUnlessOverwrite) {
  const std::string dir = scratch_dir("existing") + "/run";
  ASSERT_EQ(run_run(short_run(dir, 0.05)), 0);
  const std::string stats = read_bytes(dir + "/stats.csv");
  const std::string error = input_error(short_run(dir, 0.01));
  EXPECT_NE(error.find(dir + ": \"-o\": expected a new or empty directory"), std::string::npos) << error;
  EXPECT_EQ(read_bytes(dir + "/stats.csv"), stats);  // nothing of the earlier run touched
  RunCommandOptions overwrite = short_run(dir, 0.01);
  overwrite.overwrite = true;
  ASSERT_EQ(run_run(overwrite), 0);
  // Only the new run's 5 steps and 3 frames are left (the earlier run had 25 steps and 7 frames).
  EXPECT_EQ(nlohmann::json::parse(read_bytes(dir + "/summary.json")).at("steps"), 5);
  EXPECT_FALSE(fs::exists(dir + "/vtk/series_000003.vtp"));
  EXPECT_FALSE(fs::exists(dir + "/run_frames/frame_000003.h5"));
  EXPECT_FALSE(fs::exists(dir + "/frames/0002.png"));
}

TEST_F(RunCommand, OverwriteDeletesNothingARunDidNotWrite) {
  const std::string dir = scratch_dir("foreign");
  std::ofstream(dir + "/notes.txt") << "mine";
  RunCommandOptions overwrite = short_run(dir, 0.01);
  overwrite.overwrite = true;
  const std::string error = input_error(overwrite);
  EXPECT_NE(error.find("notes.txt, which --overwrite would delete"), std::string::npos) << error;
  EXPECT_EQ(read_bytes(dir + "/notes.txt"), "mine");
}

// `gsph run case.json -o .` with the user's case file in the directory: refused, and with
// --overwrite too, also when the case file's path is spelled differently from the directory's
// entry (compared by identity, not by name); the file is left as it was.
TEST_F(RunCommand, InputInsideTheRunDirectoryIsNeverDeletedOrOverwritten) {
  const std::string dir = scratch_dir("input_inside");
  fs::copy_file(kSmallDamBreak, dir + "/case.json");
  fs::create_directories(dir + "/sub");
  const std::string mine = read_bytes(dir + "/case.json");
  for (const bool overwrite : {false, true}) {
    RunCommandOptions options = short_run(dir, 0.01);
    options.case_file = dir + "/sub/../case.json";
    options.overwrite = overwrite;
    const std::string error = input_error(options);
    EXPECT_NE(error.find(dir + ": \"-o\""), std::string::npos)
        << error;
    EXPECT_NE(error.find("is inside it"), std::string::npos) << error;
    EXPECT_EQ(read_bytes(dir + "/case.json"), mine) << "overwrite " << overwrite;
    EXPECT_FALSE(fs::exists(dir + "/stats.csv"));
  }
}

TEST_F(RunCommand, OutputPathOfAFileIsRefused) {
  const std::string dir = scratch_dir("output_file");
  std::ofstream(dir + "/afile") << "x";
  const std::string error = input_error(short_run(dir + "/afile", 0.01));
  EXPECT_NE(error.find(dir + "/afile: \"-o\": expected a directory for the run"), std::string::npos) << error;
  EXPECT_EQ(read_bytes(dir + "/afile"), "x");
}

TEST_F(RunCommand, NerfSyntheticCameraWithoutTransformsIsRefused) {
  const std::string dir = scratch_dir("camera") + "/run";
  RunCommandOptions options = short_run(dir, 0.01);
  options.overrides.push_back("render.camera.kind=nerf_synthetic");
  const std::string error = input_error(options);
  EXPECT_NE(error.find("\"render.camera.transforms_file\": expected a NeRF-Synthetic"), std::string::npos)
      << error;
  EXPECT_FALSE(fs::exists(dir));
}

TEST_F(RunCommand, SceneThatIsADirectoryOrEmptyIsRefusedNamingIt) {
  const std::string dir = scratch_dir("scene_file");
  fs::create_directories(dir + "/scene_dir");
  std::ofstream(dir + "/empty.ply");
  for (const std::string& scene : {dir + "/scene_dir", dir + "/empty.ply", dir + "/missing.ply"}) {
    RunCommandOptions options = short_run(dir + "/run", 0.01);
    options.overrides.push_back("scene.ply=" + scene);
    const std::string error = input_error(options);
    EXPECT_NE(error.find("\"scene.ply\": expected"), std::string::npos) << error;
    EXPECT_NE(error.find(scene), std::string::npos) << error;
    EXPECT_FALSE(fs::exists(dir + "/run"));
  }
}

// A scene run says how large its fill can get before it fills (a large scene.particles_across
// fills for minutes): the line comes before the fill's own report, at the r the run uses.
TEST_F(RunCommand, SceneRunStatesTheFillExtentBeforeTheFill) {
  const std::string dir = scratch_dir("fill_extent");
  RunCommandOptions options;
  options.case_file = std::string(GSPH_SOURCE_DIR) + "/cases/default.json";
  options.output_dir = dir + "/run";
  options.quiet = true;
  options.overrides = {"scene.particles_across=12", "time.end_time_s=0.002", "render.enabled=false"};
  testing::internal::CaptureStderr();
  run_run(options);
  const std::string err = testing::internal::GetCapturedStderr();
  const std::size_t extent = err.find("filling at r = ");
  const std::size_t filled = err.find("trained Gaussians:");
  ASSERT_NE(extent, std::string::npos) << err;
  ASSERT_NE(filled, std::string::npos) << err;
  EXPECT_LT(extent, filled) << err;
  const nlohmann::json summary = nlohmann::json::parse(read_bytes(dir + "/run/summary.json"));
  char r[32];
  std::snprintf(r, sizeof r, "%.4g m", summary["scene"]["particle_radius_m"].get<double>());
  EXPECT_EQ(err.find(r, extent), extent + std::string("filling at r = ").size()) << err;
}

}  // namespace
}  // namespace gsph::app
