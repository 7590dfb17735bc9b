// An allocator whose value-less construct leaves trivial elements uninitialised, so that
// std::vector::resize only reserves memory for a buffer that is about to be written. Zero-filling
// a buffer's headroom touches its pages, which then count in the resident memory for nothing.
#pragma once
#include <memory>
#include <type_traits>
#include <utility>

namespace gsph {

template <class T>
struct UninitializedAllocator : std::allocator<T> {
  static_assert(std::is_trivially_default_constructible_v<T>, "only for trivial elements");
  template <class U>
  struct rebind {
    using other = UninitializedAllocator<U>;
  };
  UninitializedAllocator() = default;
  template <class U>
  UninitializedAllocator(const UninitializedAllocator<U>&) noexcept {}

  template <class U>
  void construct(U* p) noexcept {
    ::new (static_cast<void*>(p)) U;  // default-initialisation: no write for trivial U
  }
  template <class U, class... Args>
  void construct(U* p, Args&&... args) {
    ::new (static_cast<void*>(p)) U(std::forward<Args>(args)...);
  }
};

}  // namespace gsph
