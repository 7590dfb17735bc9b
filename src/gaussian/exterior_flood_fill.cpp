#include "gaussian/exterior_flood_fill.h"

#include "core/errors.h"

namespace gsph::gaussian {

std::vector<NodeRegion> classify_nodes(const CenteredLattice& grid,
                                       const std::vector<std::uint8_t>& band) {
  GSPH_CHECK(band.size() == grid.point_count(), "one band flag per grid node");
  std::vector<NodeRegion> region(band.size());
  for (std::size_t n = 0; n < band.size(); ++n)
    region[n] = band[n] ? NodeRegion::band : NodeRegion::enclosed;
  std::vector<std::size_t> queue;
  auto visit = [&](int i, int j, int k) {
    const std::size_t n = grid.linear(i, j, k);
    if (region[n] != NodeRegion::enclosed) return;
    region[n] = NodeRegion::exterior;
    queue.push_back(n);
  };
  for (std::size_t n = 0; n < band.size(); ++n) {
    const auto [i, j, k] = grid.indices(n);
    const bool border = i == grid.lower[0] || i == grid.upper[0] || j == grid.lower[1] ||
                        j == grid.upper[1] || k == grid.lower[2] || k == grid.upper[2];
    if (border) visit(i, j, k);
  }
  static constexpr int steps[6][3] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0},
                                      {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  for (std::size_t head = 0; head < queue.size(); ++head) {
    const auto [i, j, k] = grid.indices(queue[head]);
    for (const auto& s : steps)
      if (grid.contains(i + s[0], j + s[1], k + s[2])) visit(i + s[0], j + s[1], k + s[2]);
  }
  return region;
}

}  // namespace gsph::gaussian
