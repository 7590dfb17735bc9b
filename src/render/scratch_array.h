// An array for the rasteriser's per-frame scratch data (tens of MB at 1M Gaussians): elements are
// default-initialised (not zeroed), and on Linux a block of 4 MiB or more is 2 MiB aligned and
// advised for transparent huge pages. First-touch faults of 4 KiB pages can cost more than the
// work done in them: the 1M-Gaussian SH3 800x800 frame of bench/rasterize_bench.cpp took 25 % less
// CPU time (one thread) with huge pages on a 2-core virtual machine.
#pragma once
#include <algorithm>
#include <cstddef>
#include <cstdlib>
#include <memory>
#include <new>
#include <span>
#include <type_traits>

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace gsph::render {

template <class T>
class ScratchArray {  // owns its block: no copies
  static_assert(std::is_trivially_destructible_v<T>, "elements are never destroyed one by one");

 public:
  ScratchArray() = default;
  explicit ScratchArray(std::size_t size) : size_(size) {
    constexpr std::size_t kHugePage = std::size_t(2) << 20;  // x86-64 transparent huge page
    constexpr std::size_t kCacheLine = 64;
    static_assert(alignof(T) <= kCacheLine);
    // Blocks under two huge pages gain little from them and would waste most of one.
    const bool huge = size * sizeof(T) >= 2 * kHugePage;
    const std::size_t granule = huge ? kHugePage : kCacheLine;
    const std::size_t bytes = std::max<std::size_t>((size * sizeof(T) + granule - 1) / granule, 1) * granule;
    void* block = std::aligned_alloc(granule, bytes);
    if (block == nullptr) throw std::bad_alloc();
#if defined(__linux__) && defined(MADV_HUGEPAGE)
    if (huge) madvise(block, bytes, MADV_HUGEPAGE);  // only advice: without THP the pages stay 4 KiB
#endif
    data_.reset(static_cast<T*>(block));
    std::uninitialized_default_construct_n(data_.get(), size);
  }

  T& operator[](std::size_t i) { return data_[i]; }
  const T& operator[](std::size_t i) const { return data_[i]; }
  T* data() { return data_.get(); }
  const T* data() const { return data_.get(); }
  std::size_t size() const { return size_; }
  std::span<T> span() { return {data_.get(), size_}; }
  std::span<const T> span() const { return {data_.get(), size_}; }

 private:
  struct Free {
    void operator()(T* p) const { std::free(p); }
  };
  std::unique_ptr<T[], Free> data_;
  std::size_t size_ = 0;
};

}  // namespace gsph::render
