// Resizing a per-step table that is about to be overwritten in full (neighbour lists, pair
// kernels). std::vector::resize past the capacity copies the old contents into a buffer of twice
// the capacity (libstdc++ doubles), so while it grows the old and the new buffer coexist and the
// new one is up to twice the size needed: on a 1M-particle dam break that was the peak of the
// run's memory. Here the old buffer is released first and the new one gets a fixed headroom.
#pragma once
#include <cstddef>
#include <vector>

namespace gsph {

// Headroom of a reallocation: lists grow by a few percent per step in a splashing flow, so 10 %
// keeps reallocations to a handful per run.
inline constexpr double kDiscardingResizeHeadroom = 1.1;

// v.size() == n afterwards; its previous elements are unspecified (they may be lost).
template <class T, class Allocator>
void resize_discarding(std::vector<T, Allocator>& v, std::size_t n) {
  if (n > v.capacity()) {
    std::vector<T, Allocator>().swap(v);
    v.reserve(static_cast<std::size_t>(static_cast<double>(n) * kDiscardingResizeHeadroom) + 64);
  }
  v.resize(n);
}

// Gives back capacity beyond the headroom (after push_back doubled it), keeping the contents.
template <class T, class Allocator>
void trim_capacity(std::vector<T, Allocator>& v) {
  const auto wanted =
      static_cast<std::size_t>(static_cast<double>(v.size()) * kDiscardingResizeHeadroom) + 64;
  if (v.capacity() <= wanted + wanted / 8) return;
  std::vector<T, Allocator> trimmed;
  trimmed.reserve(wanted);
  trimmed.assign(v.begin(), v.end());
  v.swap(trimmed);
}

}  // namespace gsph
