// Pins exact restart: a run interrupted (at a frame or between frames) and resumed from its archive's
// checkpoint ends bitwise identical to an uninterrupted run, with the same frames in run.h5 and the
// VTK series; an interrupt writes a checkpoint and reports status "interrupted".
#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <iostream>
#include <string>

#include "core/interrupt.h"
#include "io/case_reader.h"
#include "io/run_archive.h"
#include "output/archive_frame_sink.h"
#include "output/case_file.h"
#include "output/run_checkpoint.h"
#include "output/vtk_frame_sink.h"
#include "sim/run_case.h"
#include "sim/simulation.h"

namespace gsph::sim {
namespace {

// The small dam break, coarsened (r = 1 cm), CFL time step, a frame every 10 steps. With the
// case's max_dt_s = 2e-3 s the clamp sets every step of the first 0.1 s, so a restart that loses
// the last dt (the CFL rule's v + dt a) is not seen; at 0.02 s the CFL rule sets every step after
// the first.
output::RunCase short_dam_break(double end_time_s, double max_dt_s = 2e-3) {
  return output::load_run_case(std::string(GSPH_SOURCE_DIR) + "/cases/small_dam_break.json",
                               {"fluid.particle_radius_m=0.01", "time.mode=cfl",
                                "time.max_dt_s=" + std::to_string(max_dt_s),
                                "time.end_time_s=" + std::to_string(end_time_s), "output.frame_interval_steps=10"});
}

std::string fresh_dir(const std::string& name) {
  const auto dir = std::filesystem::path(GSPH_BINARY_DIR) / "restart_test" / name;
  std::filesystem::remove_all(dir);
  return dir.string();
}

// The sinks of `gsph run` without the renderer: the VTK series and the archive with its checkpoints.
RunRecord run(Simulation& simulation, const output::RunCase& run_case, const std::string& dir, bool resume) {
  output::VtkFrameSink vtk("restart", simulation.settings().fluid.rest_density_kg_m3);
  output::ArchiveFrameSink archive;
  RunOptions options;
  options.run_dir = dir;
  options.sinks = {&vtk, &archive};
  options.output = run_case.output;
  options.show_progress = false;
  options.handle_interrupts = true;
  if (resume) options.resume = output::resume_from_archive(dir, simulation);
  return run_simulation(simulation, io::write_settings(run_case), options);
}

template <class T>
bool bitwise_equal(const std::vector<T>& a, const std::vector<T>& b) {
  return a.size() == b.size() && (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0);
}

void expect_same_state(const ParticleSet& a, const ParticleSet& b) {
  EXPECT_TRUE(bitwise_equal(a.position_m, b.position_m));
  EXPECT_TRUE(bitwise_equal(a.velocity_m_s, b.velocity_m_s));
  EXPECT_TRUE(bitwise_equal(a.density_kg_m3, b.density_kg_m3));
  EXPECT_TRUE(bitwise_equal(a.pressure_pa, b.pressure_pa));
  EXPECT_TRUE(bitwise_equal(a.kappa_density, b.kappa_density));
  EXPECT_TRUE(bitwise_equal(a.kappa_divergence, b.kappa_divergence));
  EXPECT_TRUE(bitwise_equal(a.covariance_m2, b.covariance_m2));
  EXPECT_TRUE(bitwise_equal(a.id, b.id));
}

class Restart : public ::testing::Test {
 protected:
  void SetUp() override { clear_interrupt(); }
  void TearDown() override { clear_interrupt(); }
};

struct SplitRun {
  const char* name;  // the test's name and its directories' suffix
  double max_dt_s, split_s, end_s;
};
class ResumeAtAFrame : public Restart, public ::testing::WithParamInterface<SplitRun> {};

TEST_P(ResumeAtAFrame, IsBitwiseIdentical) {
  const SplitRun split_run = GetParam();
  // Each instance has its own directories: ctest runs the instances at the same time.
  const std::string suffix = std::string("_") + split_run.name;
  const std::string whole_dir = fresh_dir("whole" + suffix);
  const output::RunCase whole_case = short_dam_break(split_run.end_s, split_run.max_dt_s);
  Simulation whole(whole_case.physics);
  run(whole, whole_case, whole_dir, false);

  const std::string dir = fresh_dir("split" + suffix);
  const output::RunCase first_case = short_dam_break(split_run.split_s, split_run.max_dt_s);
  Simulation first(first_case.physics);
  run(first, first_case, dir, false);
  const double checkpoint_dt_s = first.last_step().dt_s;
  const output::RunCase second_case = short_dam_break(split_run.end_s, split_run.max_dt_s);
  Simulation second(second_case.physics);
  const RunRecord record = run(second, second_case, dir, true);

  EXPECT_EQ(second.step_count(), whole.step_count());
  EXPECT_EQ(second.time_s(), whole.time_s());
  expect_same_state(second.fluid(), whole.fluid());
  EXPECT_EQ(record.steps.size(), static_cast<std::size_t>(whole.step_count()));
  const io::ArchiveSummary split = io::read_archive_summary(dir + "/run.h5");
  const io::ArchiveSummary reference = io::read_archive_summary(whole_dir + "/run.h5");
  EXPECT_EQ(split.frame_times_s, reference.frame_times_s);
  EXPECT_EQ(split.frame_steps, reference.frame_steps);
  EXPECT_EQ(split.stats.rows, reference.stats.rows);
  std::cout << "resumed at step " << first.step_count() << " (dt " << checkpoint_dt_s << " s, clamp "
            << split_run.max_dt_s << " s)\n";
}

// At the clamp the restored state does not set the step; in the CFL regime it does.
INSTANTIATE_TEST_SUITE_P(Restart, ResumeAtAFrame,
                         ::testing::Values(SplitRun{"clamped", 2e-3, 0.05, 0.1},
                                           SplitRun{"cfl_limited", 0.02, 0.1, 0.15}),
                         [](const auto& info) { return std::string(info.param.name); });

TEST_F(Restart, InterruptBetweenFramesCheckpointsAndResumes) {
  const std::string whole_dir = fresh_dir("whole_for_interrupt");
  const output::RunCase whole_case = short_dam_break(0.1);
  Simulation whole(whole_case.physics);
  run(whole, whole_case, whole_dir, false);

  const std::string dir = fresh_dir("interrupted");
  const output::RunCase first_case = short_dam_break(0.1);
  Simulation first(first_case.physics);
  // Step 17 is between the frames at steps 10 and 20: the checkpoint must not need a frame.
  first.post_step_hooks.push_back([](const PostStepContext& c) {
    if (c.step == 17) request_interrupt_for_testing(2);
  });
  const RunRecord interrupted = run(first, first_case, dir, false);
  EXPECT_EQ(interrupted.summary.value("status", ""), "interrupted");
  EXPECT_EQ(first.step_count(), 17);
  EXPECT_LT(first.step_count(), whole.step_count());
  const io::ArchiveSummary at_stop = io::read_archive_summary(dir + "/run.h5");
  EXPECT_EQ(at_stop.checkpoint_step, 17);
  EXPECT_EQ(at_stop.frame_steps, (std::vector<long>{0, 10}));

  clear_interrupt();
  const output::RunCase second_case = short_dam_break(0.1);
  Simulation second(second_case.physics);
  run(second, second_case, dir, true);
  expect_same_state(second.fluid(), whole.fluid());
  const io::ArchiveSummary resumed = io::read_archive_summary(dir + "/run.h5");
  const io::ArchiveSummary reference = io::read_archive_summary(whole_dir + "/run.h5");
  EXPECT_EQ(resumed.frame_steps, reference.frame_steps);
  EXPECT_EQ(resumed.stats.rows, reference.stats.rows);
  const auto vtk_frames = std::distance(std::filesystem::directory_iterator(dir + "/vtk"), {});
  const auto reference_frames = std::distance(std::filesystem::directory_iterator(whole_dir + "/vtk"), {});
  EXPECT_EQ(vtk_frames, reference_frames);
}

}  // namespace
}  // namespace gsph::sim
