#include "gaussian/surface_subsampling.h"

#include <algorithm>
#include <cmath>
#include <random>
#include <unordered_map>

namespace gsph::gaussian {

namespace {

struct CellKey {
  std::int64_t i, j, k;
  bool operator==(const CellKey&) const = default;
};

struct CellKeyHash {
  std::size_t operator()(const CellKey& c) const {
    return std::size_t((std::uint64_t(c.i) * 73856093ULL) ^ (std::uint64_t(c.j) * 19349663ULL) ^
                       (std::uint64_t(c.k) * 83492791ULL));
  }
};

}  // namespace

std::vector<Index> keep_most_opaque_per_cell(const ParticleSet& surface,
                                             const CenteredLattice& lattice) {
  std::unordered_map<CellKey, Index, CellKeyHash> best;
  best.reserve(surface.size());
  for (std::size_t n = 0; n < surface.size(); ++n) {
    const Vec3 u = (surface.position_m[n] - lattice.centre_m) / lattice.spacing_m;
    const CellKey cell{std::int64_t(std::floor(u.x() + 0.5)), std::int64_t(std::floor(u.y() + 0.5)),
                       std::int64_t(std::floor(u.z() + 0.5))};
    auto [it, inserted] = best.try_emplace(cell, Index(n));
    // Visiting in index order, a later Gaussian wins only if strictly more opaque.
    if (!inserted && surface.opacity[n] > surface.opacity[it->second]) it->second = Index(n);
  }
  std::vector<Index> kept;
  kept.reserve(best.size());
  for (const auto& [cell, index] : best) kept.push_back(index);
  std::sort(kept.begin(), kept.end());  // the map's order is not deterministic; this is
  return kept;
}

std::vector<Index> keep_random_fraction(std::size_t count, double fraction, std::uint64_t seed) {
  std::mt19937_64 rng(seed);  // its sequence is fixed by the C++ standard
  std::vector<Index> kept;
  for (std::size_t n = 0; n < count; ++n) {
    // A uniform double in [0, 1) from the top 53 bits (std::uniform_real_distribution is not
    // specified exactly and differs between standard libraries).
    const double u = double(rng() >> 11) * 0x1.0p-53;
    if (u < fraction) kept.push_back(Index(n));
  }
  return kept;
}

}  // namespace gsph::gaussian
