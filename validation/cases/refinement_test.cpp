// The refinement study's arithmetic: the fitted order of an exact power law, the bound on how far
// perturbed errors move it, and the rows add_refinement writes (docs/validation.md#refinement).
#include <gtest/gtest.h>

#include <cmath>

#include "validation/error_model.h"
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
  RefinementStudy study;
  study.quantity = "err";
  study.resolution_name = "dt_s";
  study.points = power_law(1.2);
  study.expected_order = 1.0;
  study.band = 0.1;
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

// E = E_inf + C h^p at uneven ratios (h = 1, 1.5, 2.5): the fit recovers p and E_inf, and the
// GCI is 1.25 times the distance of the finest point from E_inf.
TEST(ErrorModel, RecoversAnExactConstantPlusPowerLaw) {
  for (double p : {0.5, 1.0, 2.0, 4.0}) {
    std::vector<RefinementPoint> points;
    for (double h : {2.5, 1.0, 1.5}) points.push_back({h, 6.5 + 0.8 * std::pow(h, p)});
    const ErrorModel m = fit_error_model(points);
    ASSERT_TRUE(m.determined) << p;
    EXPECT_NEAR(m.order, p, 1e-9 * p) << p;
    EXPECT_NEAR(m.extrapolated, 6.5, 1e-9) << p;
    EXPECT_NEAR(m.uncertainty, 1.25 * 0.8, 1e-8) << p;
  }
}

TEST(ErrorModel, NoConvergingOrderWhenTheDifferencesOscillateOrDoNotShrink) {
  // Oscillating: E2 - E1 and E3 - E2 of opposite signs.
  ErrorModel m = fit_error_model({{1, 5.0}, {2, 6.0}, {4, 5.5}});
  EXPECT_TRUE(m.oscillatory);
  EXPECT_FALSE(m.determined);
  // Growing under refinement (E falls with h): differences of one sign but the model needs p < 0.
  m = fit_error_model({{1, 5.0}, {2, 4.0}, {4, 3.5}});
  EXPECT_FALSE(m.oscillatory);
  EXPECT_FALSE(m.determined);
  // Equal differences at equal ratios: p = 0, a straight line in ln h, no convergence.
  m = fit_error_model({{1, 3.0}, {2, 4.0}, {4, 5.0}});
  EXPECT_FALSE(m.determined);
}

TEST(Refinement, AnErrorThatTendsToAConstantIsJudgedByItsConvergedBound) {
  RefinementStudy study;
  study.quantity = "err";
  study.resolution_name = "r_m";
  for (double h : {4.0, 2.0, 1.0}) study.points.push_back({h, 6.0 + 2.0 * h * h});
  study.converged_limit = 10;
  study.converged_limit_source = "limit";
  study.relative_noise = 0.1;
  CaseResult r;
  add_refinement(r, study, "");
  const Metric& bound = r.metrics.back();
  EXPECT_EQ(bound.name, "err.converged_error_bound");
  // E_inf 6, GCI 1.25 * 2 = 2.5, noise 0.1 * 8 = 0.8.
  EXPECT_NEAR(bound.value, 9.3, 1e-9);
  EXPECT_TRUE(bound.passed());
  for (const Metric& m : r.metrics) {
    if (m.name == "err.fitted_order") {
      EXPECT_TRUE(m.report_only);
    }
  }
  // An error rising toward 9 under refinement: E_inf 9, GCI 1.25 * 0.5, noise 0.85: over the limit.
  RefinementStudy rising = study;
  rising.points = {{4.0, 7.0}, {2.0, 8.0}, {1.0, 8.5}};
  CaseResult g;
  add_refinement(g, rising, "");
  EXPECT_NEAR(g.metrics.back().value, 9 + 0.625 + 0.85, 1e-9);
  EXPECT_FALSE(g.metrics.back().passed());
  // Differences that grow under refinement have no E_inf: the largest error + noise is judged.
  RefinementStudy diverging = study;
  diverging.points = {{4.0, 3.5}, {2.0, 4.0}, {1.0, 5.0}};
  CaseResult d;
  add_refinement(d, diverging, "");
  EXPECT_NEAR(d.metrics.back().value, 5.0 + 0.5, 1e-12);
}

TEST(Refinement, StudiesRunOnlyWhenNamed) {
  for (const CaseEntry& c : all_cases())
    EXPECT_EQ(c.in_default_run, c.name.rfind("refinement_", 0) != 0) << c.name;
}

}  // namespace
}  // namespace gsph::validation
