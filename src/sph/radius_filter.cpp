#include "sph/radius_filter.h"

#include <array>
#include <bit>
#include <cstdint>

#if defined(__AVX2__)
#include <immintrin.h>
#endif

namespace gsph::sph {

// The query is a by-value copy: with a reference the compiler reloaded it for every candidate
// (the stores to `kept` might have aliased it).
std::size_t keep_within_radius_scalar(const Vec3* __restrict position,
                                      const Index* __restrict index, std::size_t count,
                                      const Vec3& x, double radius2, Index skipped,
                                      Index* __restrict kept) {
  const Vec3 query = x;
  std::size_t n = 0;
  for (std::size_t s = 0; s < count; ++s) {
    const Index j = index[s];
    kept[n] = j;
    n += static_cast<std::size_t>(((query - position[s]).squaredNorm() < radius2) & (j != skipped));
  }
  return n;
}

#if defined(__AVX2__)
namespace {

static_assert(sizeof(Vec3) == 3 * sizeof(double), "positions are packed x, y, z triples");

// For each 4-bit mask of kept lanes, the byte shuffle that moves the kept 32-bit indices to the
// front in lane order (0x80: a zero byte, written past the kept entries and overwritten later).
constexpr std::array<std::array<std::uint8_t, 16>, 16> make_compaction_table() {
  std::array<std::array<std::uint8_t, 16>, 16> table{};
  for (unsigned mask = 0; mask < 16; ++mask) {
    unsigned out = 0;
    for (unsigned lane = 0; lane < 4; ++lane)
      if (mask & (1u << lane))
        for (unsigned b = 0; b < 4; ++b, ++out)
          table[mask][out] = static_cast<std::uint8_t>(4 * lane + b);
    for (; out < 16; ++out) table[mask][out] = 0x80;
  }
  return table;
}
alignas(16) constexpr auto kCompaction = make_compaction_table();

}  // namespace

std::size_t keep_within_radius_avx2(const Vec3* position, const Index* index, std::size_t count,
                                    const Vec3& x, double radius2, Index skipped, Index* kept) {
  const __m256d qx = _mm256_set1_pd(x.x()), qy = _mm256_set1_pd(x.y()), qz = _mm256_set1_pd(x.z());
  const __m256d r2 = _mm256_set1_pd(radius2);
  const __m128i skip = _mm_set1_epi32(static_cast<int>(skipped));
  const double* p = position[0].data();
  std::size_t n = 0, s = 0;
  for (; s + 4 <= count; s += 4, p += 12) {
    // Four packed triples to x, y, z lanes: a = x0 y0 z0 x1, b = y1 z1 x2 y2, c = z2 x3 y3 z3.
    const __m256d a = _mm256_loadu_pd(p), b = _mm256_loadu_pd(p + 4), c = _mm256_loadu_pd(p + 8);
    const __m256d u = _mm256_permute2f128_pd(a, b, 0x30);  // x0 y0 x2 y2
    const __m256d v = _mm256_permute2f128_pd(a, c, 0x21);  // z0 x1 z2 x3
    const __m256d w = _mm256_permute2f128_pd(b, c, 0x30);  // y1 z1 y3 z3
    const __m256d dx = _mm256_sub_pd(qx, _mm256_blend_pd(u, v, 0b1010));
    const __m256d dy = _mm256_sub_pd(qy, _mm256_shuffle_pd(u, w, 0b0101));
    const __m256d dz = _mm256_sub_pd(qz, _mm256_blend_pd(v, w, 0b1010));
    // The scalar loop's order, every operation rounded: (x^2 + y^2) + z^2.
    const __m256d xy = _mm256_add_pd(_mm256_mul_pd(dx, dx), _mm256_mul_pd(dy, dy));
    const __m256d d2 = _mm256_add_pd(xy, _mm256_mul_pd(dz, dz));
    const __m128i j = _mm_loadu_si128(reinterpret_cast<const __m128i*>(index + s));
    const unsigned inside =
        static_cast<unsigned>(_mm256_movemask_pd(_mm256_cmp_pd(d2, r2, _CMP_LT_OQ)));
    const unsigned is_skipped =
        static_cast<unsigned>(_mm_movemask_ps(_mm_castsi128_ps(_mm_cmpeq_epi32(j, skip))));
    const unsigned mask = inside & ~is_skipped;
    const __m128i shuffle =
        _mm_load_si128(reinterpret_cast<const __m128i*>(kCompaction[mask].data()));
    // n <= s, so the four lanes written stay within the room for `count` entries.
    _mm_storeu_si128(reinterpret_cast<__m128i*>(kept + n), _mm_shuffle_epi8(j, shuffle));
    n += static_cast<std::size_t>(std::popcount(mask));
  }
  return n + keep_within_radius_scalar(position + s, index + s, count - s, x, radius2, skipped,
                                       kept + n);
}
#endif

}  // namespace gsph::sph
