// The statistics of a baseline comparison (docs/validation.md#baseline): the exact two-sided
// Mann–Whitney (Wilcoxon rank-sum) test of two ensembles of one metric, and Holm's step-down
// correction over every row a comparison tests, so that the chance of one false REGRESSION per
// comparison stays at most alpha whatever the metrics' distributions and their dependence.
#pragma once
#include <vector>

namespace gsph::validation {

struct RankSumResult {
  double p_value = 1;  // two-sided, exact (permutation distribution of the rank sum, ties mid-ranked)
  int direction = 0;   // +1: b lies above a (b's rank sum above its mean), -1 below, 0 neither
};

// Mann & Whitney 1947 / Wilcoxon 1945: the rank sum of `b` in the pooled sample, against its exact
// distribution over every split of the pooled values into groups of a's and b's sizes. NaNs are
// left out; with an empty side p = 1.
RankSumResult rank_sum_test(const std::vector<double>& a, const std::vector<double>& b);

// The smallest two-sided p-value two groups of these sizes can give (complete separation, no ties):
// 2 / C(na + nb, na). A row can be significant only when this is at most its Holm threshold.
double smallest_rank_sum_p(int na, int nb);

// Holm 1979: which of these p-values are rejected at family-wise error rate alpha (the k-th
// smallest of m against alpha / (m - k + 1), stopping at the first that is not below).
std::vector<bool> holm_rejections(const std::vector<double>& p_values, double alpha);

}  // namespace gsph::validation
