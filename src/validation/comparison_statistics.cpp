#include "validation/comparison_statistics.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <numeric>

namespace gsph::validation {

namespace {

std::vector<double> finite_or_infinite(const std::vector<double>& x) {
  std::vector<double> kept;
  for (double v : x)
    if (!std::isnan(v)) kept.push_back(v);
  return kept;
}

}  // namespace

RankSumResult rank_sum_test(const std::vector<double>& a_in, const std::vector<double>& b_in) {
  const std::vector<double> a = finite_or_infinite(a_in), b = finite_or_infinite(b_in);
  const int na = static_cast<int>(a.size()), nb = static_cast<int>(b.size()), n = na + nb;
  if (na == 0 || nb == 0) return {};
  // Pooled values sorted; tied values share the mean of their ranks. Twice the rank is an integer.
  std::vector<std::pair<double, bool>> pooled;  // value, belongs to a
  for (double v : a) pooled.push_back({v, true});
  for (double v : b) pooled.push_back({v, false});
  std::sort(pooled.begin(), pooled.end(),
            [](const auto& x, const auto& y) { return x.first < y.first; });
  std::vector<int> twice_rank(n);
  for (int i = 0; i < n;) {
    int j = i;
    while (j < n && pooled[j].first == pooled[i].first) ++j;
    for (int k = i; k < j; ++k) twice_rank[k] = i + 1 + j;  // 2 * mean of ranks i+1 .. j
    i = j;
  }
  long observed = 0;
  for (int k = 0; k < n; ++k)
    if (pooled[k].second) observed += twice_rank[k];
  const long total = std::accumulate(twice_rank.begin(), twice_rank.end(), 0L);
  // ways[j][s]: subsets of j pooled values whose twice-ranks sum to s (na of them form group a).
  std::vector<std::vector<double>> ways(na + 1, std::vector<double>(total + 1, 0.0));
  ways[0][0] = 1;
  for (int k = 0; k < n; ++k)
    for (int j = std::min(k + 1, na); j >= 1; --j)
      for (long s = total; s >= twice_rank[k]; --s) ways[j][s] += ways[j - 1][s - twice_rank[k]];
  const long mean = static_cast<long>(na) * (n + 1);  // twice na (n + 1) / 2
  const long distance = std::labs(observed - mean);
  double extreme = 0, all = 0;
  for (long s = 0; s <= total; ++s) {
    all += ways[na][s];
    if (std::labs(s - mean) >= distance) extreme += ways[na][s];
  }
  RankSumResult r;
  r.p_value = std::min(1.0, extreme / all);
  r.direction = observed < mean ? 1 : (observed > mean ? -1 : 0);
  return r;
}

double smallest_rank_sum_p(int na, int nb) {
  if (na <= 0 || nb <= 0) return 1;
  double splits = 1;  // C(na + nb, na)
  for (int k = 1; k <= na; ++k) splits = splits * (nb + k) / k;
  return std::min(1.0, 2 / splits);
}

std::vector<bool> holm_rejections(const std::vector<double>& p_values, double alpha) {
  const std::size_t m = p_values.size();
  std::vector<std::size_t> order(m);
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t x, std::size_t y) { return p_values[x] < p_values[y]; });
  std::vector<bool> rejected(m, false);
  for (std::size_t k = 0; k < m; ++k) {
    if (!(p_values[order[k]] <= alpha / static_cast<double>(m - k))) break;
    rejected[order[k]] = true;
  }
  return rejected;
}

}  // namespace gsph::validation
