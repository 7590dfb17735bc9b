// `gsph validate --baseline` on hand-made ensembles (docs/validation.md#baseline): deterministic
// rows against the round-off tolerance (no floor tied to the limit), rows whose members differ by
// the rank-sum test and Holm, FLAKY checks, removed and demoted checks, limits recomputed per run,
// and the baseline file read back as `--json` writes it (an older file refused).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "core/errors.h"
#include "validation/baseline.h"

namespace gsph::validation {
namespace {

// Perturbed members' offsets of a chaotic metric, about 1 standard deviation each (member 0 has 0).
const std::vector<double> kNoise = {0, 0.3, -1.2, 0.8, -0.4, 1.5, -0.9, 0.1, -0.6};
const std::vector<double> kOtherNoise = {0, -0.7, 1.1, 0.2, -1.4, 0.5, 0.9, -0.2, -1.0};

// A case "c" whose members have one row each: a check "err" <= limits[k] with values[k] (or a
// reported number when `limits` is empty).
CaseEnsemble ensemble(const std::vector<double>& values, std::vector<double> limits = {1.0},
                      const std::string& metric = "err") {
  CaseEnsemble e;
  e.name = "c";
  e.requested_members = static_cast<int>(values.size());
  for (std::size_t k = 0; k < values.size(); ++k) {
    CaseResult r;
    r.name = "c";
    if (limits.empty()) r.report(metric, values[k], "no limit");
    else r.at_most(metric, values[k], limits[std::min(k, limits.size() - 1)], "limit");
    e.members.push_back(r);
  }
  return e;
}

std::vector<double> around(double centre, double sigma, const std::vector<double>& noise = kNoise) {
  std::vector<double> v;
  for (double x : noise) v.push_back(centre + sigma * x);
  return v;
}

std::vector<double> same(double value, int members = 9) { return std::vector<double>(members, value); }

// The verdict of "err" after the whole comparison (Holm included).
MetricChange judged(const CaseEnsemble& before, const CaseEnsemble& now,
                    const CompareOptions& options = {}) {
  const Baseline baseline{{"c", before}};
  std::vector<MetricChange> changes = compare_case(now, baseline, options);
  apply_holm(changes);
  return changes.at(0);
}

TEST(Baseline, DeterministicRowMovingTowardItsLimitBeyondRoundOffIsARegression) {
  EXPECT_EQ(judged(ensemble(same(0.5)), ensemble(same(0.5 * (1 + 1e-6)))).verdict, Verdict::regression);
  EXPECT_EQ(judged(ensemble(same(0.5)), ensemble(same(0.5 * (1 + 1e-12)))).verdict, Verdict::same);
  EXPECT_EQ(judged(ensemble(same(0.5)), ensemble(same(0.4))).verdict, Verdict::better);
  EXPECT_EQ(judged(ensemble(same(0.5)), ensemble(same(0.5))).test, RowTest::deterministic);
}

TEST(Baseline, NoFloorTiedToTheLimitHidesAMoveOfARoundOffSizedRow) {
  // The free-fall trajectory error: 6.2e-15 against a limit of 1e-9; a 1600x move is a regression.
  EXPECT_EQ(judged(ensemble(same(6.2e-15), {1e-9}), ensemble(same(1e-11), {1e-9})).verdict,
            Verdict::regression);
}

CaseEnsemble round_off_ensemble(const std::vector<double>& values) {
  CaseEnsemble e = ensemble(values, {1e-9});
  for (CaseResult& m : e.members) m.metrics.back().round_off = true;
  return e;
}

TEST(Baseline, RoundOffRowIsJudgedByItsOrderOfMagnitude) {
  // Exact value zero: another round-off sample (3x) is the same, a 1600x growth a regression.
  MetricChange c = judged(round_off_ensemble(same(6.2e-15)), round_off_ensemble(same(1.9e-14)));
  EXPECT_EQ(c.test, RowTest::round_off);
  EXPECT_EQ(c.verdict, Verdict::same);
  EXPECT_EQ(judged(round_off_ensemble(same(6.2e-15)), round_off_ensemble(same(1e-11))).verdict,
            Verdict::regression);
  EXPECT_EQ(judged(round_off_ensemble(around(1e-15, 1e-16)), round_off_ensemble(around(5e-12, 1e-13))).verdict,
            Verdict::regression);
  EXPECT_EQ(judged(round_off_ensemble(same(1e-11)), round_off_ensemble(same(1e-15))).verdict, Verdict::better);
  // The same 3x move of a row that is not declared round-off is a regression.
  EXPECT_EQ(judged(ensemble(same(6.2e-15), {1e-9}), ensemble(same(1.9e-14), {1e-9})).verdict,
            Verdict::regression);
}

TEST(Baseline, SignificantShiftWithinRoundOffOfTheValueIsTheSame) {
  // Every member shifted by 2e-12 relative, more than the members' spread of 1e-13: significant,
  // but within the round-off tolerance of the value (a last-bit change of gravity does this).
  const CaseEnsemble before = ensemble(around(1.0, 1e-13), {2.0});
  MetricChange c = judged(before, ensemble(around(1.0 + 2e-12, 1e-13, kOtherNoise), {2.0}));
  EXPECT_LT(c.p_value, c.holm_threshold);
  EXPECT_EQ(c.verdict, Verdict::same);
  // A shift of 1e-6 relative with the same spread is a regression.
  EXPECT_EQ(judged(before, ensemble(around(1.0 + 1e-6, 1e-13, kOtherNoise), {2.0})).verdict,
            Verdict::regression);
}

TEST(Baseline, LimitRecomputedPerRunThatMovesIsJudgedOnTheMarginNotTheValue) {
  // The same values in both runs; the limit (recomputed in each run) 10 % tighter: the margin over
  // the limit shrank in every member, although the values' medians are equal.
  const MetricChange c = judged(ensemble(around(0.5, 0.01)), ensemble(around(0.5, 0.01), {0.9}));
  EXPECT_TRUE(c.relative_margin);
  EXPECT_EQ(c.test, RowTest::rank_sum);
  EXPECT_EQ(c.verdict, Verdict::regression);
}

TEST(Baseline, CaseThatDidNotRunFailsTheGateThroughItsChecks) {
  const std::vector<MetricChange> checks = judge_case_not_run(ensemble(same(0.5)));
  ASSERT_EQ(checks.size(), 1u);
  EXPECT_EQ(checks[0].verdict, Verdict::regression);
  EXPECT_TRUE(fails_gate(checks[0]));
  CompareOptions accept;
  accept.accepted_drops = {"c.err"};
  EXPECT_EQ(judge_case_not_run(ensemble(same(0.5)), accept)[0].verdict, Verdict::dropped);
  EXPECT_EQ(judge_case_not_run(ensemble(same(0.5), {}))[0].verdict, Verdict::removed);
}

TEST(Baseline, RowReportedInMemberZeroButACheckInAnotherIsACheck) {
  CaseEnsemble before = ensemble(same(0.5));
  before.members[0].metrics[0].report_only = true;  // member 0 reports it, the others check it
  CaseEnsemble now = ensemble(same(0.5), {});       // every member reports it: demoted
  const MetricChange c = judged(before, now);
  EXPECT_TRUE(c.is_check);
  EXPECT_EQ(c.verdict, Verdict::regression);
}

TEST(Baseline, ChaoticRowIsJudgedByTheRankSumTestOfThePerturbedMembers) {
  const CaseEnsemble before = ensemble(around(0.5, 0.01));
  // 5 standard deviations toward the limit: every now-member above every baseline member.
  MetricChange c = judged(before, ensemble(around(0.55, 0.01, kOtherNoise)));
  EXPECT_EQ(c.test, RowTest::rank_sum);
  EXPECT_EQ(c.base_members, 8);  // member 0 (the unperturbed start) is not a random draw
  EXPECT_EQ(c.now_members, 8);
  EXPECT_DOUBLE_EQ(c.p_value, 2.0 / 12870);
  EXPECT_EQ(c.verdict, Verdict::regression);
  EXPECT_EQ(judged(before, ensemble(around(0.45, 0.01, kOtherNoise))).verdict, Verdict::better);
  // Another draw of the same noise: not significant.
  c = judged(before, ensemble(around(0.5, 0.01, kOtherNoise)));
  EXPECT_EQ(c.verdict, Verdict::same);
  EXPECT_GT(c.p_value, 0.05);
  // Member 0 alone far off (the unperturbed start) does not decide it.
  std::vector<double> odd_first = around(0.5, 0.01, kOtherNoise);
  odd_first[0] = 0.9;
  EXPECT_EQ(judged(before, ensemble(odd_first)).verdict, Verdict::same);
}

TEST(Baseline, HolmKeepsOneFalseAlarmPerComparisonRare) {
  // 20 chaotic rows, each shifted by a p of about 0.01: alone each would be significant at 0.05,
  // together none is (Holm's first threshold is 0.05 / 20).
  const std::vector<double> shifted = {0, 1.8, 0.6, 1.3, 0.9, 2.4, 0.4, 1.5, 1.1};
  ASSERT_LT(judged(ensemble(around(0.5, 0.01)), ensemble(around(0.5, 0.01, shifted))).p_value, 0.02);
  CaseEnsemble before, now;
  for (int row = 0; row < 20; ++row) {
    const CaseEnsemble b = ensemble(around(0.5, 0.01), {1.0}, "r" + std::to_string(row));
    const CaseEnsemble n = ensemble(around(0.5, 0.01, shifted), {1.0}, "r" + std::to_string(row));
    if (row == 0) before = b, now = n;
    else
      for (std::size_t k = 0; k < b.members.size(); ++k) {
        before.members[k].metrics.push_back(b.members[k].metrics[0]);
        now.members[k].metrics.push_back(n.members[k].metrics[0]);
      }
  }
  std::vector<MetricChange> changes = compare_case(now, {{"c", before}});
  apply_holm(changes);
  ASSERT_EQ(changes.size(), 20u);
  for (const MetricChange& c : changes) {
    EXPECT_EQ(c.verdict, Verdict::same) << c.metric << " p " << c.p_value;
    EXPECT_DOUBLE_EQ(c.holm_threshold, 0.05 / 20);
  }
}

TEST(Baseline, CheckFailingInSomeMembersIsFlakyAndFailsTheGate) {
  std::vector<double> values = around(0.9, 0.05);
  values[3] = 1.02;  // over the limit 1 in one member
  const MetricChange c = judged(ensemble(around(0.9, 0.05)), ensemble(values));
  EXPECT_EQ(c.verdict, Verdict::flaky);
  EXPECT_TRUE(fails_gate(c));
  EXPECT_NE(c.reason.find("1 of 9 members"), std::string::npos) << c.reason;
}

TEST(Baseline, CrossingTheLimitInEveryMemberIsARegression) {
  const MetricChange c = judged(ensemble(same(0.999)), ensemble(same(1.001)));
  EXPECT_EQ(c.verdict, Verdict::regression);
  EXPECT_EQ(judged(ensemble(same(1.001)), ensemble(same(0.999))).verdict, Verdict::better);
}

TEST(Baseline, KnownFailureMovingFurtherIsWorseNotARegression) {
  EXPECT_EQ(judged(ensemble(same(1.5)), ensemble(same(1.6))).verdict, Verdict::worse);
  EXPECT_FALSE(fails_gate(judged(ensemble(same(1.5)), ensemble(same(1.6)))));
  EXPECT_EQ(judged(ensemble(same(1.5)), ensemble(same(1.5))).verdict, Verdict::same);
}

TEST(Baseline, RemovedOrDemotedCheckIsARegressionUnlessTheComparisonAcceptsIt) {
  const CaseEnsemble before = ensemble(same(0.5));
  CaseEnsemble removed = ensemble(same(2.0), {}, "other");  // "err" is gone
  EXPECT_EQ(judged(before, removed).verdict, Verdict::added);  // "other", a new reported number
  std::vector<MetricChange> changes = compare_case(removed, {{"c", before}});
  ASSERT_EQ(changes.size(), 2u);
  EXPECT_EQ(changes[1].metric, "err");
  EXPECT_EQ(changes[1].verdict, Verdict::regression);
  const CaseEnsemble demoted = ensemble(same(0.5), {});
  EXPECT_EQ(judged(before, demoted).verdict, Verdict::regression);
  EXPECT_NE(judged(before, demoted).reason.find("demoted"), std::string::npos);
  CompareOptions accept;
  accept.accepted_drops = {"c.err"};
  EXPECT_EQ(judged(before, demoted, accept).verdict, Verdict::dropped);
  EXPECT_EQ(compare_case(removed, {{"c", before}}, accept)[1].verdict, Verdict::dropped);
  // A reported number that is gone is listed, not a failure.
  const MetricChange gone = compare_case(removed, {{"c", ensemble(same(1.0), {})}}).at(1);
  EXPECT_EQ(gone.verdict, Verdict::removed);
  EXPECT_FALSE(fails_gate(gone));
}

TEST(Baseline, NewCheckIsAddedUnlessItFails) {
  CaseEnsemble before = ensemble(same(0.5), {}, "other");
  EXPECT_EQ(compare_case(ensemble(same(0.5)), {{"c", before}}).at(0).verdict, Verdict::added);
  EXPECT_EQ(compare_case(ensemble(same(1.5)), {{"c", before}}).at(0).verdict, Verdict::regression);
  // A reported number promoted to a check is added, and judged as a new check.
  before = ensemble(same(0.5), {});
  EXPECT_EQ(compare_case(ensemble(same(0.5)), {{"c", before}}).at(0).verdict, Verdict::added);
}

TEST(Baseline, LimitsRecomputedPerRunAreComparedAsMarginsOverTheirLimit) {
  // A round-off limit recomputed in every run, 10x the run's own round-off: value and limit move
  // together, the margin over the limit does not.
  std::vector<double> limits_before, limits_now, before, proportional, closer;
  for (std::size_t k = 0; k < kNoise.size(); ++k) {
    limits_before.push_back(1e-12 * (1 + 0.3 * kNoise[k]));
    limits_now.push_back(2e-12 * (1 + 0.3 * kOtherNoise[k]));
    before.push_back(0.1 * limits_before.back() * (1 + 0.01 * kNoise[k]));
    proportional.push_back(0.1 * limits_now.back() * (1 + 0.01 * kOtherNoise[k]));
    closer.push_back(0.5 * limits_now.back());
  }
  MetricChange c = judged(ensemble(before, limits_before), ensemble(proportional, limits_now));
  EXPECT_TRUE(c.relative_margin);
  EXPECT_EQ(c.verdict, Verdict::same) << c.p_value;
  EXPECT_EQ(judged(ensemble(before, limits_before), ensemble(closer, limits_now)).verdict,
            Verdict::regression);
}

TEST(Baseline, ReportedNumberChangesButNeverRegresses) {
  EXPECT_EQ(judged(ensemble(same(1.0), {}), ensemble(same(1.0), {})).verdict, Verdict::same);
  EXPECT_EQ(judged(ensemble(same(1.0), {}), ensemble(same(5.0), {})).verdict, Verdict::changed);
  EXPECT_EQ(judged(ensemble(around(1, 0.1), {}), ensemble(around(3, 0.1), {})).verdict,
            Verdict::changed);
  EXPECT_EQ(judged(ensemble(same(1.0), {}), ensemble(same(std::nan("")), {})).verdict,
            Verdict::changed);
}

TEST(Baseline, SideThatStoppedAtTwoMembersStandsForEqualMembers) {
  // The baseline's perturbation reached no row (member 1 equalled member 0): it stopped at two.
  CaseEnsemble before = ensemble(same(0.5, 2));
  before.requested_members = 9;
  MetricChange c = judged(before, ensemble(around(0.5, 1e-3)));
  EXPECT_EQ(c.test, RowTest::rank_sum);
  EXPECT_EQ(c.base_members, 8);
  EXPECT_EQ(c.verdict, Verdict::same);
  EXPECT_EQ(judged(before, ensemble(around(0.6, 1e-3))).verdict, Verdict::regression);
}

TEST(Baseline, MemberThatFailsACheckFailsTheGateBeforeTheOtherMembersRun) {
  const Baseline baseline{{"c", ensemble(same(0.5))}};
  EXPECT_FALSE(member_fails_gate(ensemble(same(0.6)).members[0], baseline));
  EXPECT_TRUE(member_fails_gate(ensemble(same(1.5)).members[0], baseline));
  EXPECT_TRUE(member_fails_gate(ensemble(same(0.5), {}).members[0], baseline));  // demoted
  CompareOptions accept;
  accept.accepted_drops = {"c.err"};
  EXPECT_FALSE(member_fails_gate(ensemble(same(0.5), {}).members[0], baseline, accept));
  // A known failure (it failed in every baseline member) failing again does not.
  EXPECT_FALSE(member_fails_gate(ensemble(same(1.5)).members[0], {{"c", ensemble(same(1.2))}}));
}

TEST(Baseline, MarkdownShowsTheTestAndMarksWhatFailsTheGate) {
  std::vector<double> values = around(0.9, 0.05);
  values[3] = 1.02;
  std::vector<MetricChange> changes = compare_case(ensemble(values), {{"c", ensemble(same(0.9))}});
  apply_holm(changes);
  const std::string table = to_markdown(changes);
  EXPECT_NE(table.find("**FLAKY**"), std::string::npos) << table;
  changes = compare_case(ensemble(around(0.6, 0.01)), {{"c", ensemble(around(0.5, 0.01))}});
  apply_holm(changes);
  EXPECT_NE(to_markdown(changes).find("**REGRESSION**"), std::string::npos);
  EXPECT_NE(to_markdown(changes).find("p 0.00016, Holm 0.05"), std::string::npos)
      << to_markdown(changes);
}

std::string scratch(const std::string& name) {
  return std::string(GSPH_BINARY_DIR) + "/" + name;
}

TEST(Baseline, ReadsBackWhatValidateJsonWrites) {
  CaseEnsemble e;
  e.name = "case one";
  e.requested_members = 3;
  for (int k = 0; k < 3; ++k) {
    CaseResult r;
    r.name = e.name;
    r.at_most("err", 0.25 + k, 1.0 + k, "limit");
    r.near("ratio", 1.01, 1.0 + 0.5 * k, 0.05, "tol");
    r.report("nan row", std::nan(""), "shown");
    if (k == 2) r.at_least("ran_to_its_end", 0, 1, "only member 2 diverged");
    e.members.push_back(r);
  }
  e.members[1].metrics.erase(e.members[1].metrics.begin());  // member 1 lacks "err"
  const std::string path = scratch("baseline_test.jsonl");
  std::ofstream(path) << to_json_line(e) << "\n\n";
  const Baseline b = read_baseline(path);
  const CaseEnsemble& back = b.at("case one");
  ASSERT_EQ(back.members.size(), 3u);
  EXPECT_EQ(back.requested_members, 3);
  const auto err = back.rows("err");
  EXPECT_EQ(err[0]->value, 0.25);
  EXPECT_FALSE(err[1].has_value());
  EXPECT_EQ(err[2]->value, 2.25);
  EXPECT_EQ(err[2]->limit, 3.0);
  EXPECT_EQ(back.rows("ratio")[2]->comparison, Comparison::near);
  EXPECT_EQ(back.rows("ratio")[2]->target, 2.0);
  EXPECT_TRUE(back.rows("nan row")[1]->report_only);
  EXPECT_TRUE(std::isnan(back.rows("nan row")[1]->value));
  EXPECT_FALSE(back.rows("ran_to_its_end")[0].has_value());
  EXPECT_EQ(back.rows("ran_to_its_end")[2]->value, 0);
  for (std::size_t k = 0; k < 3; ++k)
    for (const std::string& name : back.metric_names()) {
      const auto want = e.rows(name)[k], got = back.rows(name)[k];
      ASSERT_EQ(want.has_value(), got.has_value()) << name << " member " << k;
      if (want) {
        EXPECT_TRUE(same_bits(*want, *got)) << name << " member " << k;
      }
    }
  std::filesystem::remove(path);
}

TEST(Baseline, OlderFileWithoutMembersIsRefusedWithTheCommandThatRegeneratesIt) {
  const std::string path = scratch("baseline_old_test.jsonl");
  std::ofstream(path) << R"({"case":"a","passed":true,"metrics":[{"name":"x","value":1,)"
                      << R"("comparison":"<=","limit":2,"passed":true,"source":"s","noise_band":0.1}]})"
                      << "\n";
  try {
    read_baseline(path);
    FAIL() << "no error";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("line 1"), std::string::npos) << what;
    EXPECT_NE(what.find("without members"), std::string::npos) << what;
    EXPECT_NE(what.find(kRegenerateBaseline), std::string::npos) << what;
  }
  std::filesystem::remove(path);
}

TEST(Baseline, BadFileNamesItsLine) {
  const std::string path = scratch("baseline_bad_test.jsonl");
  CaseEnsemble good = ensemble(same(0.5, 2));
  std::ofstream(path) << to_json_line(good) << "\n"
                      << R"({"case":"b","format":2,"members":2,"requested_members":2,)"
                      << R"("metrics":[{"name":"x","comparison":"report","member_values":[1]}]})" << "\n";
  try {
    read_baseline(path);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("line 2"), std::string::npos) << e.what();
  }
  std::ofstream(path) << to_json_line(good) << "\n" << to_json_line(good) << "\n";
  EXPECT_THROW(read_baseline(path), InputError);  // the same case twice
  std::filesystem::remove(path);
  EXPECT_THROW(read_baseline(path), InputError);
}

TEST(Baseline, CoverageGapsNameEveryRowMissingOnEitherSide) {
  const Baseline baseline{{"c", ensemble(same(0.5, 2))}};
  CaseResult run = ensemble(same(0.5, 1)).members[0];
  EXPECT_TRUE(coverage_gaps(run, baseline).empty());
  run.report("new_row", 1, "new");
  run.metrics[0].report_only = true;  // "err" demoted
  const auto gaps = coverage_gaps(run, baseline);
  ASSERT_EQ(gaps.size(), 2u);
  EXPECT_NE(gaps[0].find("c.err: a reported number, in the baseline a check"), std::string::npos);
  EXPECT_NE(gaps[1].find("c.new_row: not in the baseline"), std::string::npos);
  CaseResult other;
  other.name = "d";
  EXPECT_EQ(coverage_gaps(other, baseline).size(), 1u);
  run.metrics.clear();
  EXPECT_NE(coverage_gaps(run, baseline).at(0).find("in the baseline, not in this run"),
            std::string::npos);
}

}  // namespace
}  // namespace gsph::validation
