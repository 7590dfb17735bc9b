// The fluid does not depend on the Gaussians' covariance model (gaussian/covariance_models.h):
// `gsph run` of the small dam break with each model leaves the same stats.csv but for the
// Gaussian column and the same positions and velocities bit for bit; and the model is applied:
// after a yu_turk run every Sigma is Yu & Turk's of the last frame's positions.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "app/run_command.h"
#include "gaussian/covariance_models.h"
#include "io/run_archive.h"
#include "validation/covariance_models.h"

namespace gsph::app {
namespace {

namespace fs = std::filesystem;

std::string run_with_model(const std::string& model) {
  const fs::path dir = fs::path(GSPH_BINARY_DIR) / "test_output" / "covariance_model_runs" / model;
  fs::remove_all(dir);
  RunCommandOptions o;
  o.case_file = std::string(GSPH_SOURCE_DIR) + "/cases/small_dam_break.json";
  o.output_dir = dir.string();
  o.quiet = true;
  o.overrides = {"fluid.particle_radius_m=0.01", "time.end_time_s=0.3",
                 "covariance.model=" + model, "covariance.relaxation_time_s=0.02"};
  EXPECT_EQ(run_run(o), 0);
  return dir.string();
}

// stats.csv's columns by name, each as its text.
std::map<std::string, std::vector<std::string>> columns_of(const std::string& path) {
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);
  std::vector<std::string> names;
  std::stringstream header(line);
  for (std::string name; std::getline(header, name, ',');) names.push_back(name);
  std::map<std::string, std::vector<std::string>> columns;
  while (std::getline(in, line)) {
    std::stringstream row(line);
    std::size_t c = 0;
    for (std::string value; std::getline(row, value, ','); ++c) columns[names.at(c)].push_back(value);
  }
  return columns;
}

TEST(CovarianceModelRuns, FluidIsTheSameForEveryModel) {
  const std::string reference = run_with_model("flow");
  const auto reference_columns = columns_of(reference + "/stats.csv");
  const int last = int(io::read_archive_summary(reference + "/run.h5").frame_times_s.size()) - 1;
  const ParticleSet reference_frame = io::read_frame(reference + "/run.h5", last);
  for (const std::string model : {"relax_to_isotropic", "yu_turk", "relax_to_yu_turk"}) {
    const std::string dir = run_with_model(model);
    const auto columns = columns_of(dir + "/stats.csv");
    ASSERT_EQ(columns.size(), reference_columns.size());
    for (const auto& [name, values] : reference_columns)
      if (name != "stretch_limited_gaussians") {
        EXPECT_EQ(columns.at(name), values) << model << ": " << name;
      }
    const ParticleSet frame = io::read_frame(dir + "/run.h5", last);
    ASSERT_EQ(frame.size(), reference_frame.size());
    EXPECT_TRUE(frame.position_m == reference_frame.position_m) << model;
    EXPECT_TRUE(frame.velocity_m_s == reference_frame.velocity_m_s) << model;
    EXPECT_FALSE(frame.covariance_m2 == reference_frame.covariance_m2) << model << ": the model changed nothing";
  }
}

TEST(CovarianceModelRuns, YuTurkSigmaIsThatOfTheLastPositions) {
  const std::string dir = run_with_model("yu_turk");
  const int last = int(io::read_archive_summary(dir + "/run.h5").frame_times_s.size()) - 1;
  const ParticleSet frame = io::read_frame(dir + "/run.h5", last);
  const double h = 4 * 0.01;
  const sph::NeighborList list = validation::neighbours_by_direct_search(frame.position_m, h);
  const gaussian::YuTurkSettings settings;
  double worst = 0;
  for (std::size_t i = 0; i < frame.size(); ++i) {
    const Mat3 expected = gaussian::yu_turk_covariance(frame.position_m, list, Index(i), h, 0.25 * h, settings);
    worst = std::max(worst, (frame.covariance_m2[i] - expected).norm() / expected.norm());
  }
  // The step's own neighbour order sums in another order: round-off, through the eigenvectors.
  EXPECT_LT(worst, 1e-9);
}

}  // namespace
}  // namespace gsph::app
