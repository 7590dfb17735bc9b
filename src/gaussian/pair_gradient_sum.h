// The pair sum under every velocity gradient of the covariance update, inline in the update's
// per-particle loop (through a call into velocity_gradient.cpp that pass was 7 % slower,
// docs/findings/performance.md).
#pragma once
#include <span>

#if defined(__AVX2__)
#include <immintrin.h>
#endif

#include "core/types.h"
#include "sph/neighborhood.h"
#include "sph/pair_kernels.h"

namespace gsph::gaussian {

// sum_k V_j (a_j - a_i) (x) grad_i W_ij over particle i's pairs, in nine scalar sums: written as an
// Eigen outer-product add, the loop was not inlined and took most of the covariance update.
template <class Field>
inline Mat3 weighted_difference_gradient_scalar(const Field& field, std::span<const double> volumes_m3,
                                                const sph::NeighborList& fluid_neighbors,
                                                std::span<const sph::PairGradient> fluid_grad_w, Index i) {
  const Vec3& a_i = field[i];
  double s00 = 0, s01 = 0, s02 = 0, s10 = 0, s11 = 0, s12 = 0, s20 = 0, s21 = 0, s22 = 0;
  const Index end = fluid_neighbors.offsets[i + 1];
  for (Index k = fluid_neighbors.offsets[i]; k < end; ++k) {
    const Index j = fluid_neighbors.indices[k];
    // Read from the stored table, so the single-precision rounding cannot be folded away.
    const float* g = fluid_grad_w[k].data();
    const double g0 = g[0], g1 = g[1], g2 = g[2];
    const double volume_j = volumes_m3[j];
    const double d0 = volume_j * (field[j][0] - a_i[0]);
    const double d1 = volume_j * (field[j][1] - a_i[1]);
    const double d2 = volume_j * (field[j][2] - a_i[2]);
    s00 += d0 * g0, s01 += d0 * g1, s02 += d0 * g2;
    s10 += d1 * g0, s11 += d1 * g1, s12 += d1 * g2;
    s20 += d2 * g0, s21 += d2 * g1, s22 += d2 * g2;
  }
  Mat3 sum;
  sum << s00, s01, s02, s10, s11, s12, s20, s21, s22;
  return sum;
}

#if defined(__AVX2__)
// The same sums with one column of the outer product per register (lanes x, y, z, unused): a
// third of the scalar loop's arithmetic.
template <class Field>
inline Mat3 weighted_difference_gradient_avx2(const Field& field, std::span<const double> volumes_m3,
                                              const sph::NeighborList& fluid_neighbors,
                                              std::span<const sph::PairGradient> fluid_grad_w, Index i) {
  const __m256i xyz = _mm256_setr_epi64x(-1, -1, -1, 0);  // a masked load never reads past x, y, z
  const __m256d a_i = _mm256_maskload_pd(field[i].data(), xyz);
  __m256d c0 = _mm256_setzero_pd(), c1 = _mm256_setzero_pd(), c2 = _mm256_setzero_pd();
  const Index end = fluid_neighbors.offsets[i + 1];
  for (Index k = fluid_neighbors.offsets[i]; k < end; ++k) {
    const Index j = fluid_neighbors.indices[k];
    const float* g = fluid_grad_w[k].data();
    const __m256d d = _mm256_mul_pd(_mm256_set1_pd(volumes_m3[j]),
                                    _mm256_sub_pd(_mm256_maskload_pd(field[j].data(), xyz), a_i));
    c0 = _mm256_fmadd_pd(d, _mm256_set1_pd(g[0]), c0);
    c1 = _mm256_fmadd_pd(d, _mm256_set1_pd(g[1]), c1);
    c2 = _mm256_fmadd_pd(d, _mm256_set1_pd(g[2]), c2);
  }
  alignas(32) double column0[4], column1[4], column2[4];
  _mm256_store_pd(column0, c0);
  _mm256_store_pd(column1, c1);
  _mm256_store_pd(column2, c2);
  Mat3 sum;
  sum << column0[0], column1[0], column2[0], column0[1], column1[1], column2[1], column0[2], column1[2],
      column2[2];
  return sum;
}
#endif

// The AVX2 loop where the build has it, else the scalar one.
template <class Field>
inline Mat3 weighted_difference_gradient(const Field& field, std::span<const double> volumes_m3,
                                         const sph::NeighborList& fluid_neighbors,
                                         std::span<const sph::PairGradient> fluid_grad_w, Index i) {
#if defined(__AVX2__)
  return weighted_difference_gradient_avx2(field, volumes_m3, fluid_neighbors, fluid_grad_w, i);
#else
  return weighted_difference_gradient_scalar(field, volumes_m3, fluid_neighbors, fluid_grad_w, i);
#endif
}

}  // namespace gsph::gaussian
