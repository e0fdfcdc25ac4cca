// The rate limits that keep a plan flyable (smc_kernels.hpp): throttle (signed: below 0 the
// speed brakes), bank and climb change by their limits; and perturbing then limiting in one pass gives the very plan of the two passes.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <random>
#include <vector>

#include "core/philox.hpp"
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

TEST(ControlLimits, PerturbingAndLimitingInOnePassIsTheTwoPasses) {
  const EnvelopeLimits e = flyable_limits();
  const PerturbationSigma sigma{0.4f, 5.0f * kDegToRad, 2.0f * kDegToRad};
  std::mt19937 gen(5);
  std::uniform_real_distribution<float> throttle(-1.0f, 1.0f), angle(-0.3f, 0.3f);
  const int h = 12;
  for (int trial = 0; trial < 200; ++trial) {
    std::vector<Control> from(h);
    for (Control& c : from) c = Control{throttle(gen), angle(gen), 0.2f * angle(gen)};
    const Control flown{throttle(gen), angle(gen), 0.0f};
    const Control* flown_or_none = trial % 3 == 0 ? nullptr : &flown;
    RngStream two_rng(7, RngPurpose::Perturbation, 1, 2, static_cast<std::uint32_t>(trial), 0);
    RngStream one_rng = two_rng;
    std::vector<Control> two(h), one(h);
    for (int k = 0; k < h; ++k) two[k] = perturb_control(e, sigma, from[k], two_rng);
    limit_plan_changes(e, flown_or_none, two.data(), h);
    perturb_plan(e, sigma, flown_or_none, from.data(), one.data(), h, one_rng);
    ASSERT_EQ(std::memcmp(one.data(), two.data(), sizeof(Control) * h), 0) << "trial " << trial;
  }
}

}  // namespace
}  // namespace tma
