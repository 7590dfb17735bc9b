// `gsph validate --baseline`: each verdict from a hand-made baseline, the round-off floor of the
// noise band, and the baseline file read back as `--json` writes it (docs/validation.md#baseline).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "core/errors.h"
#include "validation/baseline.h"

namespace gsph::validation {
namespace {

// One check "err" <= 1 with value `before` and noise band 0.01, compared with `now`.
Verdict verdict_of_at_most(double before, double now, double band = 0.01) {
  CaseResult base;
  base.name = "c";
  base.at_most("err", before, 1.0, "limit");
  base.metrics[0].noise_band = band;
  Baseline baseline{{"c", {{"err", base.metrics[0]}}}};
  CaseResult run;
  run.name = "c";
  run.at_most("err", now, 1.0, "limit");
  return compare_with_baseline(run, baseline, baseline).at(0).verdict;
}

TEST(Baseline, CheckMovingTowardItsLimitByMoreThanTheBandIsARegression) {
  EXPECT_EQ(verdict_of_at_most(0.5, 0.52), Verdict::regression);
  EXPECT_EQ(verdict_of_at_most(0.5, 0.505), Verdict::same);
  EXPECT_EQ(verdict_of_at_most(0.5, 0.48), Verdict::better);
}

TEST(Baseline, CrossingTheLimitIsARegressionWhateverTheBand) {
  EXPECT_EQ(verdict_of_at_most(0.999, 1.001, 0.5), Verdict::regression);
  EXPECT_EQ(verdict_of_at_most(1.001, 0.999, 0.5), Verdict::better);
}

TEST(Baseline, FailingCheckMovingFurtherAwayIsWorseNotARegression) {
  EXPECT_EQ(verdict_of_at_most(1.5, 1.6), Verdict::worse);
  EXPECT_EQ(verdict_of_at_most(1.5, 1.505), Verdict::same);
}

TEST(Baseline, AtLeastAndNearChecksMoveTowardTheirLimitsTheOtherWay) {
  CaseResult base;
  base.name = "c";
  base.at_least("rate", 2.0, 1.0, "limit");
  base.near("ratio", 1.01, 1.0, 0.05, "limit");
  for (Metric& m : base.metrics) m.noise_band = 0.001;
  Baseline baseline{{"c", {{"rate", base.metrics[0]}, {"ratio", base.metrics[1]}}}};
  CaseResult run = base;
  run.metrics[0].value = 1.9;   // toward 1
  run.metrics[1].value = 0.98;  // |0.98 - 1| > |1.01 - 1|: toward the tolerance
  auto changes = compare_with_baseline(run, baseline, baseline);
  EXPECT_EQ(changes.at(0).verdict, Verdict::regression);
  EXPECT_EQ(changes.at(1).verdict, Verdict::regression);
  run.metrics[0].value = 2.1;
  run.metrics[1].value = 0.995;
  changes = compare_with_baseline(run, baseline, baseline);
  EXPECT_EQ(changes.at(0).verdict, Verdict::better);
  EXPECT_EQ(changes.at(1).verdict, Verdict::better);
}

TEST(Baseline, ReportedNumberChangesButNeverRegresses) {
  CaseResult base;
  base.name = "c";
  base.report("speed", 1.0, "no limit");
  base.metrics[0].noise_band = 0.1;
  Baseline baseline{{"c", {{"speed", base.metrics[0]}}}};
  CaseResult run = base;
  run.metrics[0].value = 1.05;
  EXPECT_EQ(compare_with_baseline(run, baseline, baseline).at(0).verdict, Verdict::same);
  run.metrics[0].value = 5;
  EXPECT_EQ(compare_with_baseline(run, baseline, baseline).at(0).verdict, Verdict::changed);
}

TEST(Baseline, NewFailingCheckIsARegressionAndMissingMetricsAreListed) {
  CaseResult base;
  base.name = "c";
  base.at_most("err", 0.5, 1.0, "limit");
  Baseline baseline{{"c", {{"err", base.metrics[0]}}}};
  CaseResult diverged;
  diverged.name = "c";
  diverged.at_least("ran_to_its_end", 0, 1, "did not diverge");
  const auto changes = compare_with_baseline(diverged, baseline, baseline);
  ASSERT_EQ(changes.size(), 2u);
  EXPECT_EQ(changes[0].verdict, Verdict::regression);
  EXPECT_EQ(changes[1].verdict, Verdict::removed);
}

TEST(Baseline, NoiseBandsComeFromTheNoiseFileAndNeverGoBelowTheRoundOffFloor) {
  CaseResult base;
  base.name = "c";
  base.at_most("err", 0.5, 1.0, "limit");
  Baseline baseline{{"c", {{"err", base.metrics[0]}}}};  // no band measured
  Baseline noise = baseline;
  noise["c"]["err"].noise_band = 0.2;
  CaseResult run = base;
  run.metrics[0].value = 0.6;
  auto c = compare_with_baseline(run, baseline, noise).at(0);
  EXPECT_TRUE(c.noise_measured);
  EXPECT_DOUBLE_EQ(c.noise_band, 0.2);
  EXPECT_EQ(c.verdict, Verdict::same);
  c = compare_with_baseline(run, baseline, baseline).at(0);
  EXPECT_FALSE(c.noise_measured);
  EXPECT_DOUBLE_EQ(c.noise_band, 1e-9 * 0.5 + 1e-2 * 1.0);  // the floor alone
  EXPECT_EQ(c.verdict, Verdict::regression);
  // A measured band of zero (a deterministic metric) is raised to the floor: a last-bit change
  // of a round-off-sized value is not a regression.
  EXPECT_DOUBLE_EQ(noise_band_of(base.metrics[0], 0.0), 1e-9 * 0.5 + 1e-2);
}

TEST(Baseline, ReadsBackWhatValidateJsonWrites) {
  CaseResult r;
  r.name = "case one";
  r.at_most("err", 0.25, 1.0, "limit");
  r.near("ratio", 1.01, 1.0, 0.05, "tol");
  r.report("nan row", std::nan(""), "shown");
  r.metrics[0].noise_band = 0.125;
  const std::string path = std::string(GSPH_BINARY_DIR) + "/baseline_test.jsonl";
  std::ofstream(path) << to_json_line(r) << "\n\n";
  const Baseline b = read_baseline(path);
  const Metric& err = b.at("case one").at("err");
  EXPECT_EQ(err.value, 0.25);
  EXPECT_EQ(err.limit, 1.0);
  EXPECT_EQ(err.noise_band, 0.125);
  EXPECT_EQ(b.at("case one").at("ratio").comparison, Comparison::near);
  EXPECT_EQ(b.at("case one").at("ratio").target, 1.0);
  EXPECT_LT(b.at("case one").at("ratio").noise_band, 0);
  EXPECT_TRUE(b.at("case one").at("nan row").report_only);
  EXPECT_TRUE(std::isnan(b.at("case one").at("nan row").value));
  std::filesystem::remove(path);
}

TEST(Baseline, BadFileNamesItsLine) {
  const std::string path = std::string(GSPH_BINARY_DIR) + "/baseline_bad_test.jsonl";
  std::ofstream(path) << "{\"case\":\"a\",\"metrics\":[]}\n{\"case\":\"b\",\"metrics\":[{\"name\":1}]}\n";
  try {
    read_baseline(path);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("line 2"), std::string::npos) << e.what();
  }
  std::filesystem::remove(path);
  EXPECT_THROW(read_baseline(path), InputError);
}

}  // namespace
}  // namespace gsph::validation
