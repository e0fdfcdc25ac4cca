// The rate limits that keep a plan flyable (smc_kernels.hpp): throttle (signed: below 0 the
// speed brakes), bank and climb change by their limits, whatever the particle asked.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "core/smc_kernels.hpp"

namespace tma {
namespace {

EnvelopeLimits flyable_limits() {
  EnvelopeLimits e;
  e.throttle_min = -1.0f;  // an arrival that may use the speed brakes fully
  e.throttle_change_max = 0.3f;
  e.bank_change_max_rad = 10.0f * kDegToRad;
  e.climb_change_max_rad = 1.0f * kDegToRad;
  return e;
}

TEST(ControlLimits, PlansKeepEveryRateAndBound) {
  const EnvelopeLimits e = flyable_limits();
  const Control flown{0.7f, 0.0f, 0.0f};
  std::vector<Control> plan = {{-1.0f, 0.5f, -0.2f}, {1.0f, -0.5f, 0.2f}, {-1.0f, 0.5f, -0.2f},
                               {0.0f, 0.0f, 0.0f},   {-1.0f, 0.0f, 0.0f}, {-1.0f, 0.0f, 0.0f},
                               {1.0f, 0.0f, 0.0f}};
  limit_plan_changes(e, &flown, plan.data(), static_cast<int>(plan.size()));
  Control before = flown;
  for (const Control& c : plan) {
    EXPECT_GE(c.throttle, before.throttle - e.throttle_change_max - 1e-6f);
    EXPECT_LE(c.throttle, before.throttle + e.throttle_change_max + 1e-6f);
    EXPECT_LE(std::fabs(c.bank_rad - before.bank_rad), e.bank_change_max_rad + 1e-6f);
    EXPECT_LE(std::fabs(c.climb_rad - before.climb_rad), e.climb_change_max_rad + 1e-6f);
    EXPECT_LE(std::fabs(c.bank_rad), e.bank_max_rad);
    before = c;
  }
  EXPECT_NEAR(plan[0].throttle, 0.4f, 1e-6f);   // from 0.7: down by the limit, no brakes yet
  EXPECT_NEAR(plan[1].throttle, 0.7f, 1e-6f);   // up by the limit
  EXPECT_NEAR(plan[2].throttle, 0.4f, 1e-6f);
  EXPECT_NEAR(plan[3].throttle, 0.1f, 1e-6f);
  EXPECT_NEAR(plan[4].throttle, -0.2f, 1e-6f);  // the speed brakes: the same signed rate
  EXPECT_NEAR(plan[5].throttle, -0.5f, 1e-6f);
  EXPECT_NEAR(plan[6].throttle, -0.2f, 1e-6f);
}

}  // namespace
}  // namespace tma
