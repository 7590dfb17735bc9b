// Pins the search's innermost loop: the kept indices are exactly those a brute-force distance test
// keeps, in run order, the query's own index is dropped, and the four-wide AVX2 loop (when the
// build has it) keeps the same entries as the scalar loop for every run length, on random points,
// on a lattice and for points exactly at the radius.
#include "sph/radius_filter.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

namespace gsph::sph {
namespace {

// What the search passes when nothing is to be skipped (never a point index).
constexpr Index kNoIndexSkipped = std::numeric_limits<Index>::max();

struct CandidateRun {
  std::vector<Vec3> position;
  std::vector<Index> index;
};

CandidateRun random_run(std::size_t count, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::uniform_int_distribution<Index> id(0, 50);
  CandidateRun run;
  for (std::size_t s = 0; s < count; ++s) {
    run.position.emplace_back(u(rng), u(rng), u(rng));
    run.index.push_back(id(rng));  // repeats, so that `skipped` hits several lanes
  }
  return run;
}

// Spacing h / 2 around the origin: many points at exactly h (and on the radius in rounding).
CandidateRun lattice_run(double h) {
  CandidateRun run;
  Index k = 0;
  for (int a = -2; a <= 2; ++a)
    for (int b = -2; b <= 2; ++b)
      for (int c = -2; c <= 2; ++c) {
        run.position.push_back(Vec3(a, b, c) * (h / 2));
        run.index.push_back(k++);
      }
  return run;
}

std::vector<Index> brute_force(const CandidateRun& run, std::size_t count, const Vec3& x,
                               double radius2, Index skipped) {
  std::vector<Index> kept;
  for (std::size_t s = 0; s < count; ++s)
    if ((x - run.position[s]).squaredNorm() < radius2 && run.index[s] != skipped)
      kept.push_back(run.index[s]);
  return kept;
}

using Filter = std::size_t (*)(const Vec3*, const Index*, std::size_t, const Vec3&, double, Index,
                               Index*);

std::vector<Index> filtered(Filter filter, const CandidateRun& run, std::size_t count,
                            const Vec3& x, double radius2, Index skipped) {
  std::vector<Index> kept(count + 1, 12345);
  const std::size_t n =
      filter(run.position.data(), run.index.data(), count, x, radius2, skipped, kept.data());
  EXPECT_EQ(kept[count], 12345u) << "wrote past the room for `count` entries";
  kept.resize(n);
  return kept;
}

std::vector<Filter> filters() {
  std::vector<Filter> f = {&keep_within_radius_scalar, &keep_within_radius};
#if defined(__AVX2__)
  f.push_back(&keep_within_radius_avx2);
#endif
  return f;
}

TEST(RadiusFilter, KeepsExactlyThePointsWithinTheRadiusInRunOrder) {
  const CandidateRun run = random_run(203, 3);
  const double radius2 = 0.6 * 0.6;
  for (const Filter filter : filters())
    for (std::size_t count = 0; count <= run.position.size(); ++count)
      for (const Vec3& x : {Vec3(0, 0, 0), Vec3(0.3, -0.2, 0.5), Vec3(run.position[7])}) {
        const Index skipped = count % 3 == 0 ? 7 : kNoIndexSkipped;
        ASSERT_EQ(filtered(filter, run, count, x, radius2, skipped),
                  brute_force(run, count, x, radius2, skipped))
            << "count " << count;
      }
}

TEST(RadiusFilter, LatticePointsAtTheRadiusAgreeWithTheScalarTest) {
  // Radii through lattice points with one, two and three non-zero offsets (|r|^2 = 4, 2, 3 in
  // units of (h/2)^2), the search's usual case on an initial lattice. (These distances happen to
  // round alike in any order; the next test is the one that separates orders.)
  const double h = 0.04, a2 = (h / 2) * (h / 2);
  const CandidateRun run = lattice_run(h);
  for (const double radius2 : {h * h, 2 * a2, 3 * a2}) {
    std::size_t near_radius = 0;
    for (const Vec3& p : run.position)
      near_radius += std::abs(p.squaredNorm() - radius2) < 1e-12 * radius2;
    ASSERT_GT(near_radius, 0u);  // the case the test is for
    for (const Filter filter : filters())
      for (const Vec3& x : {Vec3(0, 0, 0), Vec3(h / 2, 0, -h / 2), Vec3(run.position[31])})
        EXPECT_EQ(filtered(filter, run, run.position.size(), x, radius2, kNoIndexSkipped),
                  brute_force(run, run.position.size(), x, radius2, kNoIndexSkipped))
            << "radius^2 " << radius2;
  }
}

TEST(RadiusFilter, PointsExactlyAtTheRadiusAreDecidedAsByEigensSquaredNorm) {
  // The radius is set to one candidate's squared distance (so that candidate is dropped: the test
  // is <) or the next double above it (kept). This file, like the filter, is compiled without
  // contraction, so the brute force rounds every operation of (dx^2 + dy^2) + dz^2; a loop that
  // rounds in another order (or fuses a product) disagrees in a good share of these cases.
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int trial = 0; trial < 2000; ++trial) {
    const CandidateRun run = random_run(8, 100 + trial);
    const Vec3 x(u(rng), u(rng), u(rng));
    const double at = (x - run.position[trial % 8]).squaredNorm();
    for (const double radius2 : {at, std::nextafter(at, 2 * at)})
      for (std::size_t f = 0; f < filters().size(); ++f)
        ASSERT_EQ(filtered(filters()[f], run, 8, x, radius2, kNoIndexSkipped),
                  brute_force(run, 8, x, radius2, kNoIndexSkipped))
            << "trial " << trial << ", filter " << f;
  }
}

TEST(RadiusFilter, DropsTheQuerysOwnIndex) {
  const CandidateRun run = lattice_run(0.04);
  for (const Filter filter : filters()) {
    const std::vector<Index> kept =
        filtered(filter, run, run.position.size(), Vec3::Zero(), 1.0, 62);
    EXPECT_EQ(kept.size(), run.position.size() - 1);
    EXPECT_EQ(std::count(kept.begin(), kept.end(), 62u), 0);
  }
}

}  // namespace
}  // namespace gsph::sph
