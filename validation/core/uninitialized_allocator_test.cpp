// Pins what the neighbour search's buffers rely on (core/uninitialized_allocator.h): resizing
// writes nothing into new elements, while copies on growth and explicit values still work.
#include <gtest/gtest.h>

#include <numeric>
#include <vector>

#include "core/discarding_resize.h"
#include "core/uninitialized_allocator.h"

namespace gsph {
namespace {

TEST(UninitializedAllocator, ConstructWithoutValueWritesNothing) {
  // unsigned char: the one type whose indeterminate value may be read.
  UninitializedAllocator<unsigned char> allocator;
  unsigned char slot = 0xAB;
  std::allocator_traits<UninitializedAllocator<unsigned char>>::construct(allocator, &slot);
  EXPECT_EQ(slot, 0xAB);
  std::allocator_traits<UninitializedAllocator<unsigned char>>::construct(allocator, &slot, 7);
  EXPECT_EQ(slot, 7);
}

TEST(UninitializedAllocator, GrowthKeepsTheContentsAndExplicitValuesFill) {
  std::vector<int, UninitializedAllocator<int>> v(100);
  std::iota(v.begin(), v.end(), 0);
  v.resize(100000);  // reallocates: the first 100 are copied
  for (int k = 0; k < 100; ++k) ASSERT_EQ(v[k], k);
  v.resize(100);
  v.resize(200, -1);
  for (int k = 100; k < 200; ++k) ASSERT_EQ(v[k], -1);
}

TEST(UninitializedAllocator, WorksWithTheDiscardingResize) {
  std::vector<int, UninitializedAllocator<int>> v;
  resize_discarding(v, 1000);
  EXPECT_EQ(v.size(), 1000u);
  std::iota(v.begin(), v.end(), 0);
  v.reserve(4000);
  trim_capacity(v);
  EXPECT_LT(v.capacity(), 2000u);
  for (int k = 0; k < 1000; ++k) ASSERT_EQ(v[k], k);
}

}  // namespace
}  // namespace gsph
