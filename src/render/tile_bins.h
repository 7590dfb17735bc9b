// Binning of splats into 16x16-pixel tiles, as the 3DGS reference's duplicateWithKeys (Kerbl et
// al. 2023): one entry per (tile, Gaussian) with a key that sorts front to back. Each tile's range
// is sorted on its own (sort_tile_front_to_back), so that a tile can be sorted where it is drawn.
#pragma once
#include <bit>
#include <cstdint>
#include <span>
#include <vector>

#include "core/types.h"
#include "render/projection.h"
#include "render/scratch_array.h"
#include "render/splat.h"

namespace gsph::render {

struct TileBins {
  std::vector<std::size_t> begin;    // [n_tiles + 1] offsets into keys; tile = ty * tiles_x + tx
  ScratchArray<std::uint64_t> keys;  // depth_index_key per entry, unsorted within a tile
};

// View depth (> 0.2, so its IEEE bit pattern orders like the value) in the high word, Gaussian
// index in the low word: ties in depth keep index order, as the reference's stable radix sort over
// keys emitted in index order.
inline std::uint64_t depth_index_key(float depth_m, Index i) {
  return (std::uint64_t(std::bit_cast<std::uint32_t>(depth_m)) << 32) | i;
}
inline Index key_gaussian_index(std::uint64_t key) { return Index(key & 0xffffffffu); }

// Every non-empty footprint ([n], indexed by Gaussian) into each tile of its rectangle. Each tile's
// entries come out in increasing Gaussian index for any thread count.
TileBins bin_into_tiles(std::span<const SplatFootprint> footprints, const TileGrid& grid);

// Sorts one tile's keys front to back: a stable LSD radix sort on the depth word, 8 bits per pass,
// passes skipped where every key has the same byte. Given keys in increasing index order (as
// bin_into_tiles emits them), the result is ascending keys. `scratch` is working memory.
void sort_tile_front_to_back(std::span<std::uint64_t> keys, std::vector<std::uint64_t>& scratch);

}  // namespace gsph::render
