// The neighbour search's innermost loop: of a contiguous run of grid points, keep the indices of
// those closer than the radius to a query point. Every candidate is written and kept only if it
// passes, so there is no data-dependent branch (about half the candidates fail). Built with AVX2
// (x86-64-v3, cmake/instruction_set.cmake), four candidates are tested at once; the result is the scalar
// loop's, entry for entry (radius_filter_test).
#pragma once
#include <cstddef>

#include "core/types.h"

namespace gsph::sph {

// Writes to `kept` the indices index[s] (s < count) with |x - position[s]|^2 < radius2 and
// index[s] != skipped, in run order, and returns how many. `kept` must have room for `count`.
// The squared distance is Eigen's squaredNorm, (dx^2 + dy^2) + dz^2, with every operation rounded:
// radius_filter.cpp is compiled without contraction (src/sph/CMakeLists.txt), because GCC fuses
// a * b + c differently at different optimisation levels (and in intrinsics too), and the AVX2
// loop must decide exactly as the scalar one.
std::size_t keep_within_radius_scalar(const Vec3* position, const Index* index, std::size_t count,
                                      const Vec3& x, double radius2, Index skipped, Index* kept);

#if defined(__AVX2__)
std::size_t keep_within_radius_avx2(const Vec3* position, const Index* index, std::size_t count,
                                    const Vec3& x, double radius2, Index skipped, Index* kept);
#endif

inline std::size_t keep_within_radius(const Vec3* position, const Index* index, std::size_t count,
                                      const Vec3& x, double radius2, Index skipped, Index* kept) {
#if defined(__AVX2__)
  return keep_within_radius_avx2(position, index, count, x, radius2, skipped, kept);
#else
  return keep_within_radius_scalar(position, index, count, x, radius2, skipped, kept);
#endif
}

}  // namespace gsph::sph
