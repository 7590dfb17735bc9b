// The statistics of `gsph validate --baseline` (docs/validation.md#baseline): the exact rank-sum
// test against textbook values and against enumerating every split, and Holm's step-down; under
// the null hypothesis a comparison of many rows raises a false rejection in at most alpha of the
// comparisons.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "validation/comparison_statistics.h"

namespace gsph::validation {
namespace {

// The rank-sum test done the slow way: every split of the pooled sample into groups of a's size.
double enumerated_p(const std::vector<double>& a, const std::vector<double>& b) {
  std::vector<double> pooled = a;
  pooled.insert(pooled.end(), b.begin(), b.end());
  const int n = static_cast<int>(pooled.size()), na = static_cast<int>(a.size());
  std::vector<double> rank(n);
  for (int i = 0; i < n; ++i) {
    double below = 0, equal = 0;
    for (int j = 0; j < n; ++j) below += pooled[j] < pooled[i], equal += pooled[j] == pooled[i];
    rank[i] = below + (equal + 1) / 2;  // mid-rank of a tie
  }
  double observed = 0;
  for (int i = 0; i < na; ++i) observed += rank[i];
  const double mean = na * (n + 1) / 2.0;
  long extreme = 0, all = 0;
  for (unsigned mask = 0; mask < (1u << n); ++mask) {
    if (__builtin_popcount(mask) != na) continue;
    double sum = 0;
    for (int i = 0; i < n; ++i)
      if (mask & (1u << i)) sum += rank[i];
    ++all;
    extreme += std::abs(sum - mean) >= std::abs(observed - mean) - 1e-9;
  }
  return static_cast<double>(extreme) / all;
}

TEST(RankSum, CompleteSeparationGivesTheSmallestPossibleP) {
  // 2 of the C(6, 3) = 20 splits are as extreme (both tails).
  const RankSumResult r = rank_sum_test({1, 2, 3}, {4, 5, 6});
  EXPECT_DOUBLE_EQ(r.p_value, 0.1);
  EXPECT_EQ(r.direction, 1);  // b above a
  EXPECT_EQ(rank_sum_test({4, 5, 6}, {1, 2, 3}).direction, -1);
  EXPECT_DOUBLE_EQ(smallest_rank_sum_p(3, 3), 0.1);
  EXPECT_DOUBLE_EQ(smallest_rank_sum_p(8, 8), 2.0 / 12870);
  std::vector<double> a, b;
  for (int k = 0; k < 8; ++k) a.push_back(k), b.push_back(100 + k);
  EXPECT_DOUBLE_EQ(rank_sum_test(a, b).p_value, 2.0 / 12870);
}

TEST(RankSum, TextbookValueForFourAgainstFour) {
  // U = 1 (one pair out of order): P(U <= 1) = 2 / 70 in each tail, 4 / 70 two-sided.
  EXPECT_DOUBLE_EQ(rank_sum_test({1, 2, 3, 5}, {4, 6, 7, 8}).p_value, 4.0 / 70);
}

TEST(RankSum, EqualSamplesAndAllTiesGiveOne) {
  EXPECT_DOUBLE_EQ(rank_sum_test({1, 2, 3}, {1, 2, 3}).p_value, 1.0);
  const RankSumResult ties = rank_sum_test({5, 5, 5, 5}, {5, 5, 5});
  EXPECT_DOUBLE_EQ(ties.p_value, 1.0);
  EXPECT_EQ(ties.direction, 0);
  EXPECT_DOUBLE_EQ(rank_sum_test({}, {1, 2}).p_value, 1.0);
}

TEST(RankSum, TiesAndUnequalSizesAgreeWithEnumeratingEverySplit) {
  std::mt19937 rng(7);
  std::uniform_int_distribution<int> small(0, 4);  // few distinct values: many ties
  for (int trial = 0; trial < 40; ++trial) {
    const int na = 2 + trial % 6, nb = 3 + (trial / 6) % 5;
    std::vector<double> a(na), b(nb);
    for (double& x : a) x = small(rng);
    for (double& x : b) x = small(rng) + (trial % 3);
    EXPECT_NEAR(rank_sum_test(a, b).p_value, enumerated_p(a, b), 1e-12) << "trial " << trial;
  }
}

TEST(RankSum, NaNsAreLeftOut) {
  EXPECT_DOUBLE_EQ(rank_sum_test({1, 2, std::nan(""), 3}, {4, 5, 6}).p_value, 0.1);
}

TEST(Holm, StepsDownWhereBonferroniStops) {
  // Bonferroni (0.05 / 3 for all) rejects only 0.012; Holm then compares 0.02 with 0.05 / 2.
  EXPECT_EQ(holm_rejections({0.02, 0.5, 0.012}, 0.05), (std::vector<bool>{true, false, true}));
  // It stops at the first p over its threshold: 0.03 > 0.05 / 2 keeps 0.04 < 0.05 unrejected.
  EXPECT_EQ(holm_rejections({0.04, 0.001, 0.03}, 0.05), (std::vector<bool>{false, true, false}));
  EXPECT_TRUE(holm_rejections({}, 0.05).empty());
}

// Many rows of harmless noise (both sides drawn from one distribution, 8 against 8 members as a
// comparison tests them): the share of comparisons with any rejection stays at most alpha.
TEST(Holm, ComparisonsOfNoiseRaiseAFalseRejectionInAtMostAlphaOfThem) {
  std::mt19937 rng(11);
  std::normal_distribution<double> noise(0, 1);
  const int comparisons = 1000, rows = 10;
  int alarms = 0;
  for (int t = 0; t < comparisons; ++t) {
    std::vector<double> p;
    for (int r = 0; r < rows; ++r) {
      std::vector<double> a(8), b(8);
      for (double& x : a) x = noise(rng);
      for (double& x : b) x = noise(rng);
      p.push_back(rank_sum_test(a, b).p_value);
    }
    const std::vector<bool> rejected = holm_rejections(p, 0.05);
    alarms += std::count(rejected.begin(), rejected.end(), true) > 0;
  }
  // alpha = 0.05 gives at most 50 of 1000 on average (binomial sd 7); 10 rows without the
  // correction would give about 1 - 0.95^10 = 40 %.
  EXPECT_LE(alarms, 50 + 3 * 7);
  EXPECT_GT(alarms, 0);
}

}  // namespace
}  // namespace gsph::validation
