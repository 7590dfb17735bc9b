// `gsph validate` end to end on fast cases (docs/validation.md#baseline): an unchanged tree
// compares with no REGRESSION and no added or removed row (exit 0); a baseline whose members sat
// further from a limit, a check the run demotes or removes make the same run fail the gate (exit
// 1) unless the drop is accepted; `--ensemble` writes every member; `--list` names the default
// run; wrong flag combinations and an older baseline file are InputErrors.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "app/validate_command.h"
#include "core/errors.h"
#include "validation/baseline.h"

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

std::string json_of(const std::vector<std::string>& names, int ensemble) {
  ValidateOptions o;
  o.names = names;
  o.json = true;
  o.ensemble = ensemble;
  return validate(o).second;
}

// momentum as a baseline line of 8 perturbed members (run once: seconds).
nlohmann::json momentum_baseline() {
  static const nlohmann::json line =
      nlohmann::json::parse(json_of({"momentum"}, validation::kMinTestMembers));
  return line;
}

std::string write(const std::string& name, const nlohmann::json& line) {
  const std::string path = scratch(name);
  std::ofstream(path) << line.dump() << '\n';
  return path;
}

std::pair<int, std::string> compare(const std::string& baseline, const std::vector<std::string>& names,
                                    const std::vector<std::string>& accept = {}) {
  ValidateOptions o;
  o.names = names;
  o.baseline_file = baseline;
  o.accept_dropped = accept;
  return validate(o);
}

TEST(ValidateCommand, UnchangedTreeComparesWithNoRegressionAndNoAddedOrRemovedRow) {
  const std::string baseline = scratch("unchanged.jsonl");
  std::ofstream(baseline) << json_of({"momentum", "kernel_moments"}, validation::kMinTestMembers);
  const auto [status, out] = compare(baseline, {"momentum", "kernel_moments"});
  EXPECT_EQ(status, 0) << out;
  EXPECT_NE(out.find("REGRESSION: 0, FLAKY: 0,"), std::string::npos) << out;
  EXPECT_NE(out.find("added: 0, removed: 0, dropped: 0"), std::string::npos) << out;
  EXPECT_NE(out.find("Mann-Whitney on up to 8 / 8 perturbed members"), std::string::npos) << out;
}

TEST(ValidateCommand, MembersThatSatFurtherFromTheLimitMakeARegression) {
  nlohmann::json line = momentum_baseline();
  nlohmann::json& check = line["metrics"][0];  // max_momentum_change_per_step_over_sum_m_abs_v
  ASSERT_EQ(check["comparison"], "<=");
  // Every baseline member had the check a tenth of its limit further from it than this run.
  for (nlohmann::json& v : check["member_values"]) v = v.get<double>() - 0.1 * check["limit"].get<double>();
  const auto [status, out] = compare(write("moved.jsonl", line), {"momentum"});
  EXPECT_EQ(status, 1) << out;
  EXPECT_NE(out.find("| momentum | " + check["name"].get<std::string>()), std::string::npos) << out;
  EXPECT_NE(out.find("**REGRESSION**"), std::string::npos) << out;
}

// The reported row of momentum, made a check in the baseline: this run demotes it.
TEST(ValidateCommand, DemotingACheckFailsTheGateUnlessTheComparisonAcceptsIt) {
  nlohmann::json line = momentum_baseline();
  nlohmann::json* reported = nullptr;
  for (nlohmann::json& m : line["metrics"])
    if (m["comparison"] == "report") reported = &m;
  ASSERT_NE(reported, nullptr) << line.dump();
  (*reported)["comparison"] = "<=";
  (*reported)["limit"] = 1.0;
  (*reported)["member_limits"] = nlohmann::json::array();
  for (std::size_t k = 0; k < (*reported)["member_values"].size(); ++k)
    (*reported)["member_limits"].push_back(1.0);
  const std::string baseline = write("demoted.jsonl", line);
  const std::string row = "momentum." + (*reported)["name"].get<std::string>();
  const auto [status, out] = compare(baseline, {"momentum"});
  EXPECT_EQ(status, 1) << out;
  EXPECT_NE(out.find("check demoted to reported"), std::string::npos) << out;
  const auto [accepted, accepted_out] = compare(baseline, {"momentum"}, {row});
  EXPECT_EQ(accepted, 0) << accepted_out;
  EXPECT_NE(accepted_out.find("dropped: 1"), std::string::npos) << accepted_out;
}

TEST(ValidateCommand, RemovingACheckFailsTheGate) {
  nlohmann::json line = momentum_baseline();
  nlohmann::json gone = line["metrics"][0];
  gone["name"] = "a_check_this_run_no_longer_has";
  line["metrics"].push_back(gone);
  const auto [status, out] = compare(write("removed.jsonl", line), {"momentum"});
  EXPECT_EQ(status, 1) << out;
  EXPECT_NE(out.find("check removed"), std::string::npos) << out;
}

TEST(ValidateCommand, EnsembleWritesEveryMember) {
  const nlohmann::json line = nlohmann::json::parse(json_of({"momentum"}, 2));
  EXPECT_EQ(line["members"], 3);
  for (const nlohmann::json& m : line["metrics"]) ASSERT_EQ(m["member_values"].size(), 3u) << m.dump();
  // The reported drift depends on the start: each member (its own seed) moves it its own way.
  const nlohmann::json& drift = line["metrics"][1]["member_values"];
  EXPECT_NE(drift[0], drift[1]) << line.dump();
  EXPECT_NE(drift[1], drift[2]) << line.dump();
}

TEST(ValidateCommand, ListNamesTheDefaultRun) {
  ValidateOptions o;
  o.list = true;
  const auto [status, out] = validate(o);
  EXPECT_EQ(status, 0);
  EXPECT_EQ(out.rfind("kernel_moments\n", 0), 0u) << out;
  EXPECT_NE(out.find("\nmomentum\n"), std::string::npos) << out;
  EXPECT_EQ(out.find("refinement_"), std::string::npos) << out;  // named only
}

TEST(ValidateCommand, WrongFlagCombinationsAreInputErrors) {
  ValidateOptions o;
  o.names = {"momentum"};
  o.ensemble = -2;
  EXPECT_THROW(run_validate(o), InputError);
  o.ensemble = -1;
  o.accept_dropped = {"momentum.x"};
  EXPECT_THROW(run_validate(o), InputError);  // --accept-dropped without --baseline
  o.accept_dropped.clear();
  o.member = 2;
  o.ensemble = 1;
  EXPECT_THROW(run_validate(o), InputError);  // --member with --ensemble
  o.member = 0;
  o.ensemble = -1;
  o.baseline_file = scratch("missing.jsonl");
  EXPECT_THROW(run_validate(o), InputError);
  std::ofstream(o.baseline_file) << json_of({"momentum"}, 1);
  EXPECT_THROW(run_validate(o), InputError);  // one perturbed member: too few to test
  std::ofstream(o.baseline_file) << momentum_baseline().dump() << '\n';
  o.ensemble = 3;
  EXPECT_THROW(run_validate(o), InputError);  // --ensemble below 8 with --baseline
  o.ensemble = -1;
  o.json = true;
  EXPECT_THROW(run_validate(o), InputError);  // --json with --baseline
  o.json = false;
  o.accept_dropped = {"momentum.no_such_check"};
  EXPECT_THROW(run_validate(o), InputError);
  // An older baseline (format 1: one value and a noise band per metric) is refused.
  nlohmann::json old = momentum_baseline();
  old.erase("format");
  std::ofstream(o.baseline_file) << old.dump() << '\n';
  o.accept_dropped.clear();
  EXPECT_THROW(run_validate(o), InputError);
  std::filesystem::remove(o.baseline_file);
}

}  // namespace
}  // namespace gsph::app
