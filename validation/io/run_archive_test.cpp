// Pins the run archive: frames in the H5Part layout, our own groups beside them, a checkpoint that
// restores every particle field bitwise, resume keeping earlier frames, and clear errors for files
// that are not ours.
#include "io/run_archive.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "core/errors.h"
#include "io/hdf5_file.h"
#include "validation/io/sample_particles.h"

namespace gsph::io {
namespace {

std::string fresh_dir(const std::string& name) {
  const auto dir = std::filesystem::path(GSPH_BINARY_DIR) / "run_archive_test" / name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir.string();
}

Table stats_with_rows(int rows) {
  Table t{{"step", "time_s"}, {}};
  for (int r = 0; r < rows; ++r) t.rows.push_back({double(r), 0.001 * r});
  return t;
}

TEST(RunArchive, FramesStatsAndCheckpointRoundTrip) {
  const std::string dir = fresh_dir("round_trip");
  RunArchive archive(dir, {"{\"description\": \"t\"}", "0.1.0", "HDF5 " + h5::library_version()});
  ParticleSet p = testing_support::sample_particles(500, 2, 11);
  std::map<long, Table> convergence{{3, Table{{"iteration", "density_error_percent"}, {{0, 1.0}, {1, 0.1}}}}};
  std::vector<std::vector<Vec3>> positions_of_frame;
  for (int k = 0; k < 3; ++k) {
    positions_of_frame.push_back(p.position_m);
    Checkpoint cp{p, 0.01 * k, 10L * k, k + 1, {{"dt_s", 1e-3 + k}}};
    archive.add_frame(0.01 * k, 10L * k, p, stats_with_rows(10 * k + 1), convergence, cp);
    p.position_m[0].x() += 1;
  }
  const ArchiveSummary s = read_archive_summary(archive.path());
  EXPECT_EQ(s.frame_times_s, (std::vector<double>{0.0, 0.01, 0.02}));
  EXPECT_EQ(s.frame_steps, (std::vector<long>{0, 10, 20}));
  EXPECT_EQ(s.particle_count, 500u);
  EXPECT_EQ(s.stats.rows.size(), 21u);
  EXPECT_EQ(s.convergence_steps, std::vector<long>{3});
  EXPECT_EQ(s.case_json, "{\"description\": \"t\"}");
  ASSERT_TRUE(s.has_checkpoint);
  EXPECT_EQ(s.checkpoint_step, 20);

  const Checkpoint cp = read_checkpoint(archive.path());
  p.position_m[0].x() -= 1;  // the last checkpoint was taken before the final increment
  EXPECT_EQ(cp.fluid.position_m, p.position_m);
  EXPECT_EQ(cp.fluid.velocity_m_s, p.velocity_m_s);
  EXPECT_EQ(cp.fluid.mass_kg, p.mass_kg);
  EXPECT_EQ(cp.fluid.kappa_density, p.kappa_density);
  EXPECT_EQ(cp.fluid.kappa_divergence, p.kappa_divergence);
  EXPECT_EQ(cp.fluid.covariance_m2, p.covariance_m2);
  EXPECT_EQ(cp.fluid.deformation, p.deformation);
  EXPECT_EQ(cp.fluid.sh_coefficients, p.sh_coefficients);
  EXPECT_EQ(cp.fluid.sh_degree, 2);
  EXPECT_EQ(cp.fluid.id, p.id);
  EXPECT_EQ(cp.fluid.seeded, p.seeded);
  EXPECT_EQ(cp.scalars.at("dt_s"), 1e-3 + 2);
  EXPECT_EQ(cp.frames_written, 3);

  const ParticleSet frame1 = read_frame(archive.path(), 1);
  EXPECT_EQ(frame1.position_m[0].x(), p.position_m[0].x() - 1);  // frame 1 was one increment earlier
  // Every coordinate in its own dataset x, y, z (the sample's coordinates all differ).
  EXPECT_EQ(frame1.position_m, positions_of_frame[1]);
  EXPECT_EQ(frame1.covariance_m2, p.covariance_m2);
}

TEST(RunArchive, ResumeKeepsFramesUpToTheCheckpoint) {
  const std::string dir = fresh_dir("resume");
  const ParticleSet p = testing_support::sample_particles(50, 0, 3);
  {
    RunArchive archive(dir, {"{}", "v", "l"});
    archive.add_frame(0.0, 0, p, stats_with_rows(1), {}, Checkpoint{p, 0.0, 0, 1, {}});
    archive.add_frame(0.1, 5, p, stats_with_rows(6), {}, Checkpoint{p, 0.1, 5, 2, {}});
  }
  RunArchive resumed = RunArchive::resume(dir);
  EXPECT_EQ(resumed.frame_count(), 2);
  resumed.add_frame(0.2, 10, p, stats_with_rows(11), {}, Checkpoint{p, 0.2, 10, 3, {}});
  EXPECT_EQ(read_archive_summary(resumed.path()).frame_times_s, (std::vector<double>{0.0, 0.1, 0.2}));
}

TEST(RunArchive, ForeignFilesAreClearErrors) {
  const std::string dir = fresh_dir("foreign");
  const std::string text_file = dir + "/not_hdf5.h5";
  std::ofstream(text_file) << "hello";
  EXPECT_THROW(read_archive_summary(text_file), InputError);
  const std::string other = dir + "/other.h5";
  {
    h5::Handle f = h5::create_file(other);
    h5::Handle g = h5::create_group(f.id(), "data");
  }
  try {
    read_checkpoint(other);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("not a run archive"), std::string::npos) << e.what();
  }
  EXPECT_THROW(read_archive_summary(dir + "/missing.h5"), InputError);
}

TEST(RunArchive, MissingFrameFileIsAClearError) {
  const std::string dir = fresh_dir("missing_frame");
  const ParticleSet p = testing_support::sample_particles(20, 0, 4);
  RunArchive archive(dir, {"{}", "v", "l"});
  archive.add_frame(0.0, 0, p, stats_with_rows(1), {}, Checkpoint{p, 0.0, 0, 1, {}});
  std::filesystem::remove(dir + "/run_frames/frame_000000.h5");
  try {
    read_archive_summary(archive.path());
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("run_frames"), std::string::npos) << e.what();
  }
}

TEST(RunArchive, FrameDatasetOfWrongLengthIsAClearError) {
  const std::string dir = fresh_dir("short_frame");
  const ParticleSet p = testing_support::sample_particles(20, 0, 4);
  RunArchive archive(dir, {"{}", "v", "l"});
  archive.add_frame(0.0, 0, p, stats_with_rows(1), {}, Checkpoint{p, 0.0, 0, 1, {}});
  // The frame rewritten with a density of 3 values for 20 particles.
  h5::write_file_atomically(dir + "/run_frames/frame_000000.h5", [&](hid_t f) {
    h5::Handle g = h5::create_group(f, "Step#0");
    h5::write_double_attribute(g.id(), "TimeValue", 0.0);
    h5::write_double_attribute(g.id(), "step", 0.0);
    const std::vector<double> zeros(p.size(), 0.0);
    for (const char* name : {"x", "y", "z", "velocity_0", "velocity_1", "velocity_2"})
      h5::write_doubles(g.id(), name, zeros);
    h5::write_doubles(g.id(), "density", std::vector<double>(3, 1000.0));
  });
  try {
    read_frame(archive.path(), 0);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("frame dataset density has the wrong length"),
              std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace gsph::io
