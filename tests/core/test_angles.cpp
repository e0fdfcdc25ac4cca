// fast_atan2, the rollout's atan2 on both backends: it must be std::atan2 to float precision
// in every quadrant and on the axes, and keep a NaN a NaN.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "core/angles.hpp"

namespace tma {
namespace {

TEST(Angles, FastAtan2IsStdAtan2ToFloatPrecision) {
  std::mt19937 gen(7);
  std::uniform_real_distribution<float> unit(-1.0f, 1.0f), octaves(-20.0f, 20.0f);
  double worst = 0.0;
  for (int i = 0; i < 1000000; ++i) {
    const float y = unit(gen) * std::exp2(octaves(gen)), x = unit(gen) * std::exp2(octaves(gen));
    worst = std::fmax(worst, std::fabs(fast_atan2(y, x) - std::atan2(static_cast<double>(y), static_cast<double>(x))));
  }
  EXPECT_LT(worst, 3e-7);  // float's own spacing at pi is 2.4e-7
  for (float x : {-2.0f, -1e-30f, 1e-30f, 3.0f}) {
    for (float y : {-5.0f, 0.0f, 7.0f}) {
      EXPECT_NEAR(fast_atan2(y, x), std::atan2(y, x), 3e-7) << y << ", " << x;
      EXPECT_NEAR(fast_atan2(x, y), std::atan2(x, y), 3e-7) << x << ", " << y;
    }
  }
  EXPECT_EQ(fast_atan2(0.0f, 0.0f), 0.0f);
  EXPECT_TRUE(std::isnan(fast_atan2(NAN, 1.0f)));
  EXPECT_TRUE(std::isnan(fast_atan2(1.0f, NAN)));
}

}  // namespace
}  // namespace tma
