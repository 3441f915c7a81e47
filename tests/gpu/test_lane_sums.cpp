// lane_sum_first (core/exec/hd.h) gives a group's first lane the bits of lane_sum's butterfly,
// for every lane count, in warps where some groups have returned (label gpu).
#include <gtest/gtest.h>

#include <cstring>
#include <cmath>
#include <random>

#include "core/solver/engine_base.h"

#if defined(BREACH_WITH_CUDA)
#include "tests/gpu/lane_sums.h"
#endif

namespace breach {
namespace {

TEST(LaneSums, ScratchSumsMatchTheShuffleButterflyBitForBit) {
#if !defined(BREACH_WITH_CUDA)
  GTEST_SKIP() << "CPU-only build";
#else
  if (!cuda_available()) GTEST_SKIP() << "no CUDA device";
  std::mt19937 rng(23);
  // Values of mixed magnitude and sign, so that the order of additions shows in the bits.
  std::uniform_real_distribution<float> mant(-1.0f, 1.0f);
  std::uniform_int_distribution<int> expo(-12, 12);
  for (int lanes : {2, 4, 8, 16, 32}) {
    std::vector<float> v(4 * 128 * 11);
    for (float& x : v) x = std::ldexp(mant(rng), expo(rng));
    const testing::LaneSums r = testing::lane_sums_on_device(lanes, v);
    const int groups = 4 * 128 / lanes;
    int compared = 0, order_shows = 0;
    for (int g = 0; g < groups; g += 2) {
      for (int k = 0; k < r.values_per_thread; ++k) {
        const float a = r.by_shuffle[g * r.values_per_thread + k], b = r.by_scratch[g * r.values_per_thread + k];
        EXPECT_EQ(std::memcmp(&a, &b, sizeof a), 0) << lanes << " lanes, group " << g << ", value " << k << ": " << a << " against " << b;
        double serial = 0, magnitude = 0;  // the sum in double, and the size of its round-off in float
        for (int l = 0; l < lanes; ++l) {
          serial += double(v[(g * lanes + l) * r.values_per_thread + k]);
          magnitude += std::abs(double(v[(g * lanes + l) * r.values_per_thread + k]));
        }
        float s = 0;  // the plain left-to-right sum, to show the test can tell orders apart
        for (int l = 0; l < lanes; ++l) s += v[(g * lanes + l) * r.values_per_thread + k];
        order_shows += s != a;
        EXPECT_NEAR(a, serial, 6e-8 * lanes * magnitude) << lanes << " lanes, group " << g;  // a sum at all
        ++compared;
      }
    }
    EXPECT_GT(compared, 0);
    if (lanes >= 8) {
      EXPECT_GT(order_shows, 0) << "the values never told the butterfly's order from the serial one";
    }
  }
#endif
}

}  // namespace
}  // namespace breach
