// `gsph validate --baseline` end to end on a fast case: an unchanged tree has no regression (exit
// 0); a baseline in which a check sat further from its limit makes the same run a regression (exit
// 1); `--ensemble` writes a noise band per metric; wrong flag combinations are InputErrors.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "app/validate_command.h"
#include "core/errors.h"

namespace gsph::app {
namespace {

std::string scratch(const std::string& name) {
  const std::string dir = std::string(GSPH_BINARY_DIR) + "/test_output/validate_command";
  std::filesystem::create_directories(dir);
  return dir + "/" + name;
}

// Runs `gsph validate` with these options; returns the exit status and what it printed.
std::pair<int, std::string> validate(const ValidateOptions& options) {
  testing::internal::CaptureStdout();
  const int status = run_validate(options);
  return {status, testing::internal::GetCapturedStdout()};
}

std::string json_of(const std::vector<std::string>& names, int ensemble = 0) {
  ValidateOptions o;
  o.names = names;
  o.json = true;
  o.ensemble = ensemble;
  return validate(o).second;
}

TEST(ValidateCommand, UnchangedTreeHasNoRegression) {
  const std::string baseline = scratch("unchanged.jsonl");
  std::ofstream(baseline) << json_of({"momentum", "kernel_moments"});
  ValidateOptions o;
  o.names = {"momentum", "kernel_moments"};
  o.baseline_file = baseline;
  const auto [status, out] = validate(o);
  EXPECT_EQ(status, 0) << out;
  EXPECT_EQ(out.find("REGRESSION |"), std::string::npos) << out;
  EXPECT_NE(out.find("REGRESSION: 0,"), std::string::npos) << out;
}

TEST(ValidateCommand, CheckThatMovedTowardItsLimitIsARegression) {
  nlohmann::json line = nlohmann::json::parse(json_of({"momentum"}));
  nlohmann::json& check = line["metrics"][0];  // max_momentum_change_per_step_over_sum_m_abs_v
  ASSERT_EQ(check["comparison"], "<=");
  // The baseline had the check a tenth of its limit further from it than this run.
  check["value"] = check["value"].get<double>() - 0.1 * check["limit"].get<double>();
  const std::string baseline = scratch("moved.jsonl");
  std::ofstream(baseline) << line.dump() << '\n';
  ValidateOptions o;
  o.names = {"momentum"};
  o.baseline_file = baseline;
  const auto [status, out] = validate(o);
  EXPECT_EQ(status, 1) << out;
  EXPECT_NE(out.find("| momentum | " + check["name"].get<std::string>()), std::string::npos);
  EXPECT_NE(out.find("**REGRESSION**"), std::string::npos) << out;
}

TEST(ValidateCommand, EnsembleWritesANoiseBandPerMetric) {
  const nlohmann::json line = nlohmann::json::parse(json_of({"momentum"}, 1));
  for (const nlohmann::json& m : line["metrics"]) {
    ASSERT_TRUE(m.contains("noise_band")) << m.dump();
    EXPECT_GE(m["noise_band"].get<double>(), 0) << m.dump();
  }
  // The reported drift depends on the start: a perturbed member moves it.
  EXPECT_GT(line["metrics"][1]["noise_band"].get<double>(), 0) << line.dump();
}

TEST(ValidateCommand, WrongFlagCombinationsAreInputErrors) {
  ValidateOptions o;
  o.names = {"momentum"};
  o.ensemble = -1;
  EXPECT_THROW(run_validate(o), InputError);
  o.ensemble = 0;
  o.noise_file = "x.jsonl";
  EXPECT_THROW(run_validate(o), InputError);  // --noise without --baseline
  o.noise_file.clear();
  o.baseline_file = scratch("missing.jsonl");
  EXPECT_THROW(run_validate(o), InputError);
  std::ofstream(o.baseline_file) << json_of({"momentum"});
  o.json = true;
  EXPECT_THROW(run_validate(o), InputError);  // --json with --baseline
  std::filesystem::remove(o.baseline_file);
}

}  // namespace
}  // namespace gsph::app
