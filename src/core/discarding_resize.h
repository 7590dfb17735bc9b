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

// The capacity a reallocation for n elements gets.
inline std::size_t capacity_with_headroom(std::size_t n) {
  return static_cast<std::size_t>(static_cast<double>(n) * kDiscardingResizeHeadroom) + 64;
}

// v.size() == n afterwards; its previous elements are unspecified (they may be lost).
template <class T, class Allocator>
void resize_discarding(std::vector<T, Allocator>& v, std::size_t n) {
  if (n > v.capacity()) {
    std::vector<T, Allocator>().swap(v);
    v.reserve(capacity_with_headroom(n));
  }
  v.resize(n);
}

// v.size() == n afterwards with its first `keep` elements kept (keep <= v.size()), the others
// unspecified: a reallocation copies only those `keep` and gives the new buffer the headroom.
template <class T, class Allocator>
void resize_keeping(std::vector<T, Allocator>& v, std::size_t keep, std::size_t n) {
  if (n > v.capacity()) {
    v.resize(keep);
    v.reserve(capacity_with_headroom(n));
  }
  v.resize(n);
}

// Gives back capacity beyond the headroom (after push_back doubled it), keeping the contents.
template <class T, class Allocator>
void trim_capacity(std::vector<T, Allocator>& v) {
  const std::size_t wanted = capacity_with_headroom(v.size());
  if (v.capacity() <= wanted + wanted / 8) return;
  std::vector<T, Allocator> trimmed;
  trimmed.reserve(wanted);
  trimmed.assign(v.begin(), v.end());
  v.swap(trimmed);
}

}  // namespace gsph
