// Counting-sort binning of splats into tiles (see tile_bins.h).
#include "render/tile_bins.h"

#include <omp.h>

#include <algorithm>
#include <array>
#include <utility>

namespace gsph::render {

TileBins bin_into_tiles(std::span<const SplatFootprint> footprints, const TileGrid& grid) {
  const std::size_t n = footprints.size();
  const std::size_t n_tiles = std::size_t(grid.tiles_x) * grid.tiles_y;
  TileBins bins;
  bins.begin.assign(n_tiles + 1, 0);
  // Each thread counts, then writes, the entries of its own contiguous block of Gaussians into
  // slots that the prefix sum over (tile, thread) reserves, blocks in thread order: no atomics, and
  // every tile lists its entries in increasing index order whatever the thread count.
  std::vector<std::size_t> cursor;  // [n_threads][n_tiles]: count, then next slot
#pragma omp parallel
  {
    const std::size_t n_threads = std::size_t(omp_get_num_threads());
    const std::size_t thread = std::size_t(omp_get_thread_num());
#pragma omp single
    cursor.assign(n_threads * n_tiles, 0);
    std::size_t* own = cursor.data() + thread * n_tiles;
    const std::size_t first = n * thread / n_threads, last = n * (thread + 1) / n_threads;
    for (std::size_t i = first; i < last; ++i) {
      const SplatFootprint& f = footprints[i];
      for (int ty = f.y_begin; ty < f.y_end; ++ty)
        for (int tx = f.x_begin; tx < f.x_end; ++tx) ++own[std::size_t(ty) * grid.tiles_x + tx];
    }
#pragma omp barrier
#pragma omp single
    {
      std::size_t offset = 0;
      for (std::size_t tile = 0; tile < n_tiles; ++tile) {
        bins.begin[tile] = offset;
        for (std::size_t t = 0; t < n_threads; ++t) {
          const std::size_t count = cursor[t * n_tiles + tile];
          cursor[t * n_tiles + tile] = offset;
          offset += count;
        }
      }
      bins.begin[n_tiles] = offset;
      bins.keys = ScratchArray<std::uint64_t>(offset);
    }
    for (std::size_t i = first; i < last; ++i) {
      const SplatFootprint& f = footprints[i];
      if (f.empty()) continue;
      const std::uint64_t key = depth_index_key(f.depth_m, Index(i));
      for (int ty = f.y_begin; ty < f.y_end; ++ty)
        for (int tx = f.x_begin; tx < f.x_end; ++tx)
          bins.keys[own[std::size_t(ty) * grid.tiles_x + tx]++] = key;
    }
  }
  return bins;
}

void sort_tile_front_to_back(std::span<std::uint64_t> keys, std::vector<std::uint64_t>& scratch) {
  if (keys.size() < 2) return;
  constexpr int kPasses = 4, kBuckets = 256;
  std::array<std::array<std::uint32_t, kBuckets>, kPasses> histograms{};
  for (const std::uint64_t key : keys)
    for (int pass = 0; pass < kPasses; ++pass) ++histograms[pass][(key >> (32 + 8 * pass)) & 0xff];
  if (scratch.size() < keys.size()) scratch.resize(keys.size());
  std::uint64_t* from = keys.data();
  std::uint64_t* to = scratch.data();
  for (int pass = 0; pass < kPasses; ++pass) {
    std::array<std::uint32_t, kBuckets>& histogram = histograms[pass];
    const int shift = 32 + 8 * pass;
    if (histogram[(from[0] >> shift) & 0xff] == keys.size()) continue;  // all keys share this byte
    std::uint32_t offset = 0;
    for (std::uint32_t& count : histogram) offset += std::exchange(count, offset);
    for (std::size_t k = 0; k < keys.size(); ++k) to[histogram[(from[k] >> shift) & 0xff]++] = from[k];
    std::swap(from, to);
  }
  if (from != keys.data()) std::copy(from, from + keys.size(), keys.data());
}

}  // namespace gsph::render
