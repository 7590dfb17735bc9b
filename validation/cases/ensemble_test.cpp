// The noise ensemble: member 0 is the case as written; a member k > 0 moves each starting
// coordinate by at most 1e-9 of the spacing, differently for each member; the band is 3 sample
// standard deviations (docs/validation.md#noise-bands).
#include <gtest/gtest.h>

#include <cmath>

#include "validation/ensemble.h"

namespace gsph::validation {
namespace {

std::vector<Vec3> lattice() {
  std::vector<Vec3> x;
  for (int i = 0; i < 50; ++i) x.push_back(Vec3(i, 2 * i, -i) * 0.01);
  return x;
}

TEST(Ensemble, MemberZeroIsTheCaseAsWritten) {
  std::vector<Vec3> x = lattice();
  perturb_for_ensemble(x, 0.01, 0);
  EXPECT_EQ(x, lattice());
}

TEST(Ensemble, MembersMoveEveryParticleByAtMostOneBillionthOfTheSpacing) {
  const double spacing = 0.01;
  std::vector<Vec3> one = lattice(), two = lattice();
  perturb_for_ensemble(one, spacing, 1);
  perturb_for_ensemble(two, spacing, 2);
  const std::vector<Vec3> start = lattice();
  double largest = 0, smallest = 1;
  for (std::size_t i = 0; i < start.size(); ++i) {
    const double d = (one[i] - start[i]).cwiseAbs().maxCoeff();
    largest = std::max(largest, d);
    smallest = std::min(smallest, d);
    EXPECT_NE(one[i], two[i]) << i;
  }
  EXPECT_LE(largest, 1e-9 * spacing);
  EXPECT_GT(largest, 0.5e-9 * spacing);  // the whole range is used
  EXPECT_GT(smallest, 0.0);
}

TEST(Ensemble, NoiseBandIsThreeSampleStandardDeviations) {
  EXPECT_DOUBLE_EQ(noise_band_from_members({1, 2, 3}), 3.0);  // s = 1 (n - 1 in the denominator)
  EXPECT_DOUBLE_EQ(noise_band_from_members({4, 4, 4}), 0.0);
  EXPECT_DOUBLE_EQ(noise_band_from_members({1, std::nan(""), 3}), 3 * std::sqrt(2.0));
  EXPECT_TRUE(std::isnan(noise_band_from_members({1})));
}

}  // namespace
}  // namespace gsph::validation
