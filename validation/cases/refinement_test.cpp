// The refinement study's arithmetic: the fitted order of an exact power law, the bound on how far
// perturbed errors move it, and the rows add_refinement writes (docs/validation.md#refinement).
#include <gtest/gtest.h>

#include <cmath>

#include "validation/refinement.h"

namespace gsph::validation {
namespace {

std::vector<RefinementPoint> power_law(double order, double scale = 3.0) {
  std::vector<RefinementPoint> points;
  for (double h : {0.04, 0.02, 0.015, 0.01}) points.push_back({h, scale * std::pow(h, order)});
  return points;
}

TEST(Refinement, FittedOrderOfAnExactPowerLaw) {
  EXPECT_NEAR(fitted_order(power_law(1)), 1, 1e-12);
  EXPECT_NEAR(fitted_order(power_law(2.5, 0.1)), 2.5, 1e-12);
  EXPECT_NEAR(fitted_order(power_law(0)), 0, 1e-12);
  EXPECT_TRUE(std::isnan(fitted_order({{0.1, 1.0}})));
  EXPECT_TRUE(std::isnan(fitted_order({{0.1, 1.0}, {0.05, 0.0}})));
}

TEST(Refinement, ChangeBoundIsReachedByTheWorstPerturbation) {
  // Moving ln(error) by +eps above the mean ln h and by -eps below it changes the slope most.
  std::vector<RefinementPoint> points = power_law(2);
  const double eps = 0.01;
  double mean_x = 0;
  for (const auto& p : points) mean_x += std::log(p.resolution) / points.size();
  std::vector<RefinementPoint> worst = points;
  for (auto& p : worst) p.error *= std::exp(std::log(p.resolution) > mean_x ? eps : -eps);
  const double bound = order_change_bound(points, std::vector<double>(points.size(), eps));
  EXPECT_NEAR(fitted_order(worst) - 2, bound, 1e-12);
  EXPECT_GT(bound, 0);
}

TEST(Refinement, RelativeNoiseBandIsTheBandOverTheMean) {
  EXPECT_DOUBLE_EQ(relative_noise_band({1, 2, 3}), 3.0 / 2.0);  // s = 1, mean 2
}

TEST(Refinement, RowsAreOnePerResolutionAndACheckOfTheOrder) {
  CaseResult r;
  r.name = "c";
  RefinementStudy study{"err", "dt_s", power_law(1.2), 1.0, 0.1, "theory", "spread"};
  add_refinement(r, study, "");
  ASSERT_EQ(r.metrics.size(), 5u);
  for (int i = 0; i < 4; ++i) EXPECT_TRUE(r.metrics[i].report_only);
  const Metric& order = r.metrics[4];
  EXPECT_EQ(order.name, "err.fitted_order");
  EXPECT_EQ(order.comparison, Comparison::near);
  EXPECT_NEAR(order.value, 1.2, 1e-12);
  EXPECT_FALSE(order.passed());  // 1.2 is outside 1 +- 0.1
  study.band = 0.25;
  CaseResult wide;
  add_refinement(wide, study, "");
  EXPECT_TRUE(wide.metrics[4].passed());
}

TEST(Refinement, StudiesRunOnlyWhenNamed) {
  for (const CaseEntry& c : all_cases())
    EXPECT_EQ(c.in_default_run, c.name.rfind("refinement_", 0) != 0) << c.name;
}

}  // namespace
}  // namespace gsph::validation
