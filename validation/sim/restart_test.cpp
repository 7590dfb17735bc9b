// Pins exact restart: a run interrupted (at a frame or between frames) and resumed from its archive's
// checkpoint ends bitwise identical to an uninterrupted run, with the same frames in run.h5 and the
// VTK series; an interrupt writes a checkpoint and reports status "interrupted".
#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>

#include "core/interrupt.h"
#include "io/case_reader.h"
#include "io/run_archive.h"
#include "sim/case_settings.h"
#include "sim/run_case.h"
#include "sim/simulation.h"
#include "sim/vtk_frame_sink.h"

namespace gsph::sim {
namespace {

// The small dam break, coarsened (r = 1 cm), CFL time step (so the restored last dt matters),
// a frame every 10 steps.
CaseSettings short_dam_break(double end_time_s) {
  nlohmann::json effective;
  return load_case(std::string(GSPH_SOURCE_DIR) + "/cases/small_dam_break.json",
                   {"fluid.particle_radius_m=0.01", "time.mode=cfl", "time.end_time_s=" + std::to_string(end_time_s),
                    "output.frame_interval_steps=10"},
                   &effective);
}

std::string fresh_dir(const std::string& name) {
  const auto dir = std::filesystem::path(GSPH_BINARY_DIR) / "restart_test" / name;
  std::filesystem::remove_all(dir);
  return dir.string();
}

RunRecord run(Simulation& simulation, const std::string& dir, bool resume) {
  VtkFrameSink vtk("restart", simulation.settings().fluid.rest_density_kg_m3);
  RunOptions options;
  options.run_dir = dir;
  options.sinks = {&vtk};
  options.show_progress = false;
  options.resume = resume;
  options.handle_interrupts = true;
  return run_simulation(simulation, io::write_settings(simulation.settings()), options);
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

TEST_F(Restart, ResumeAtAFrameIsBitwiseIdentical) {
  const std::string whole_dir = fresh_dir("whole");
  Simulation whole(short_dam_break(0.1));
  run(whole, whole_dir, false);

  const std::string dir = fresh_dir("split");
  Simulation first(short_dam_break(0.05));
  run(first, dir, false);
  Simulation second(short_dam_break(0.1));
  const RunRecord record = run(second, dir, true);

  EXPECT_EQ(second.step_count(), whole.step_count());
  EXPECT_EQ(second.time_s(), whole.time_s());
  expect_same_state(second.fluid(), whole.fluid());
  EXPECT_EQ(record.steps.size(), static_cast<std::size_t>(whole.step_count()));
  const io::ArchiveSummary split = io::read_archive_summary(dir + "/run.h5");
  const io::ArchiveSummary reference = io::read_archive_summary(whole_dir + "/run.h5");
  EXPECT_EQ(split.frame_times_s, reference.frame_times_s);
  EXPECT_EQ(split.frame_steps, reference.frame_steps);
  EXPECT_EQ(split.stats.rows, reference.stats.rows);
}

TEST_F(Restart, InterruptBetweenFramesCheckpointsAndResumes) {
  const std::string whole_dir = fresh_dir("whole_for_interrupt");
  Simulation whole(short_dam_break(0.1));
  run(whole, whole_dir, false);

  const std::string dir = fresh_dir("interrupted");
  Simulation first(short_dam_break(0.1));
  // Step 17 is between the frames at steps 10 and 20: the checkpoint must not need a frame.
  first.post_step_hooks.push_back([](const PostStepContext& c) {
    if (c.step == 17) request_interrupt_for_testing(2);
  });
  const RunRecord interrupted = run(first, dir, false);
  EXPECT_EQ(interrupted.summary.value("status", ""), "interrupted");
  EXPECT_EQ(first.step_count(), 17);
  EXPECT_LT(first.step_count(), whole.step_count());
  const io::ArchiveSummary at_stop = io::read_archive_summary(dir + "/run.h5");
  EXPECT_EQ(at_stop.checkpoint_step, 17);
  EXPECT_EQ(at_stop.frame_steps, (std::vector<long>{0, 10}));

  clear_interrupt();
  Simulation second(short_dam_break(0.1));
  run(second, dir, true);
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
