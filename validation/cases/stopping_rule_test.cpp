// The stopping iteration the case `stopping_rule` requires of a solve (validation/stopping_rule.h),
// on histories written out by hand.
#include <gtest/gtest.h>

#include "validation/stopping_rule.h"

namespace gsph::validation {
namespace {

sph::SolveReport history(double initial, std::vector<double> errors) {
  sph::SolveReport r;
  r.initial_error_percent = initial;
  r.history_percent = std::move(errors);
  return r;
}

sph::JacobiSolveSettings solve(int min_iterations, int max_iterations = 100) {
  sph::JacobiSolveSettings s;
  s.min_iterations = min_iterations;
  s.max_iterations = max_iterations;
  return s;
}

TEST(StoppingRule, FirstIterationAtOrBelowTheToleranceFromMinIterationsOn) {
  const sph::SolveReport h = history(8, {4, 2, 1, 0.5});
  EXPECT_EQ(required_stop(h, solve(1), 3), 2);
  EXPECT_EQ(required_stop(h, solve(1), 2), 2);    // at the tolerance stops
  EXPECT_EQ(required_stop(h, solve(1), 0.6), 4);
  EXPECT_EQ(required_stop(h, solve(2), 5), 2);    // below it already, but min_iterations first
  EXPECT_EQ(required_stop(h, solve(3), 5), 3);
  EXPECT_EQ(required_stop(h, solve(1), 0.1), -1); // the history ends first
}

TEST(StoppingRule, NoIterationWhenAllowedAndTheStartMeetsTheTolerance) {
  const sph::SolveReport h = history(0.5, {0.25});
  EXPECT_EQ(required_stop(h, solve(0), 1), 0);
  EXPECT_EQ(required_stop(h, solve(1), 1), 1);
}

TEST(StoppingRule, TheCapStopsASolveThatHasNotReachedItsTolerance) {
  const sph::SolveReport h = history(8, {4, 2, 1, 0.5});
  EXPECT_EQ(required_stop(h, solve(1, 3), 0.1), 3);
}

}  // namespace
}  // namespace gsph::validation
