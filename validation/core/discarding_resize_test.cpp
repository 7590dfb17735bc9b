// Pins the growth rule of the per-step tables (core/discarding_resize.h): a fixed headroom instead
// of std::vector's doubling, growth that keeps a prefix, and trimming that keeps the contents.
#include <gtest/gtest.h>

#include <numeric>

#include "core/discarding_resize.h"

namespace gsph {
namespace {

std::size_t headroom_capacity(std::size_t n) {
  return static_cast<std::size_t>(static_cast<double>(n) * kDiscardingResizeHeadroom) + 64;
}

TEST(DiscardingResize, GrowthGetsTheHeadroomNotDoubleTheCapacity) {
  std::vector<int> v(1000);
  v.resize(v.capacity());  // full: a std::vector::resize by one element would double it
  const std::size_t n = v.size() + 1;
  resize_discarding(v, n);
  EXPECT_EQ(v.size(), n);
  EXPECT_EQ(v.capacity(), headroom_capacity(n));
}

TEST(DiscardingResize, WithinTheCapacityKeepsTheBuffer) {
  std::vector<int> v;
  resize_discarding(v, 500);
  const int* buffer = v.data();
  resize_discarding(v, 520);  // 520 < 1.1 * 500 + 64
  EXPECT_EQ(v.data(), buffer);
  EXPECT_EQ(v.size(), 520u);
  resize_discarding(v, 10);
  EXPECT_EQ(v.data(), buffer);
  EXPECT_EQ(v.size(), 10u);
}

TEST(ResizeKeeping, ReallocationKeepsThePrefixAndGetsTheHeadroom) {
  std::vector<int> v(1000);
  std::iota(v.begin(), v.end(), 0);
  v.resize(v.capacity());  // full: any growth reallocates
  const std::size_t n = 3 * v.size();
  resize_keeping(v, 100, n);
  EXPECT_EQ(v.size(), n);
  EXPECT_EQ(v.capacity(), headroom_capacity(n));
  for (int k = 0; k < 100; ++k) ASSERT_EQ(v[k], k);
}

TEST(ResizeKeeping, WithinTheCapacityKeepsTheBufferAndItsContents) {
  std::vector<int> v;
  v.reserve(2000);
  v.resize(1000);
  std::iota(v.begin(), v.end(), 0);
  const int* buffer = v.data();
  resize_keeping(v, 1000, 1500);
  EXPECT_EQ(v.data(), buffer);
  EXPECT_EQ(v.size(), 1500u);
  for (int k = 0; k < 1000; ++k) ASSERT_EQ(v[k], k);
}

TEST(TrimCapacity, GivesBackDoubledCapacityAndKeepsTheContents) {
  std::vector<int> v;
  for (int k = 0; k < 10000; ++k) v.push_back(k);  // doubling leaves up to 2x the size
  v.reserve(2 * v.size());
  trim_capacity(v);
  EXPECT_EQ(v.capacity(), headroom_capacity(10000));
  std::vector<int> expected(10000);
  std::iota(expected.begin(), expected.end(), 0);
  EXPECT_EQ(v, expected);
}

TEST(TrimCapacity, LeavesACapacityNearTheHeadroomAlone) {
  std::vector<int> v;
  resize_discarding(v, 10000);
  const int* buffer = v.data();
  trim_capacity(v);
  EXPECT_EQ(v.data(), buffer);
}

}  // namespace
}  // namespace gsph
