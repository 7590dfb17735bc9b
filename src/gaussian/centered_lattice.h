// A block of a cubic lattice anchored at a centre point, x = centre + spacing * (i, j, k) for
// integer i, j, k in [lower, upper]: the 4r opacity grid and the 2r seed lattice of the internal
// filling share the centre, so every grid node is also a seed-lattice point.
#pragma once
#include <array>
#include <cmath>
#include <cstddef>

#include "core/types.h"

namespace gsph::gaussian {

struct CenteredLattice {
  Vec3 centre_m = Vec3::Zero();
  double spacing_m = 1;
  std::array<int, 3> lower{0, 0, 0};  // inclusive index bounds per axis
  std::array<int, 3> upper{0, 0, 0};

  int extent(int axis) const { return upper[axis] - lower[axis] + 1; }
  std::size_t point_count() const {
    return std::size_t(extent(0)) * std::size_t(extent(1)) * std::size_t(extent(2));
  }
  // Linear index, x fastest.
  std::size_t linear(int i, int j, int k) const {
    return (std::size_t(k - lower[2]) * std::size_t(extent(1)) + std::size_t(j - lower[1])) *
               std::size_t(extent(0)) +
           std::size_t(i - lower[0]);
  }
  std::array<int, 3> indices(std::size_t linear_index) const {
    const std::size_t nx = extent(0), ny = extent(1);
    return {int(linear_index % nx) + lower[0], int((linear_index / nx) % ny) + lower[1],
            int(linear_index / (nx * ny)) + lower[2]};
  }
  bool contains(int i, int j, int k) const {
    return i >= lower[0] && i <= upper[0] && j >= lower[1] && j <= upper[1] && k >= lower[2] &&
           k <= upper[2];
  }
  Vec3 point(int i, int j, int k) const { return centre_m + spacing_m * Vec3(i, j, k); }
  Vec3 point(std::size_t linear_index) const {
    const auto [i, j, k] = indices(linear_index);
    return point(i, j, k);
  }
};

// The lattice of `spacing` centred on the box centre whose points cover [min, max] grown by
// `padding_cells` spacings on each side. With padding 0 every point lies inside the box.
inline CenteredLattice lattice_over_box(const Vec3& min_m, const Vec3& max_m, double spacing_m,
                                        int padding_cells) {
  CenteredLattice g;
  g.centre_m = 0.5 * (min_m + max_m);
  g.spacing_m = spacing_m;
  for (int a = 0; a < 3; ++a) {
    const int half = int(std::floor(0.5 * (max_m[a] - min_m[a]) / spacing_m)) + padding_cells;
    g.lower[a] = -half;
    g.upper[a] = half;
  }
  return g;
}

}  // namespace gsph::gaussian
