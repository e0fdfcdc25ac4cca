// The update clock is drift-free (tick k at start + k P, whatever the loop did) and skips
// the ticks a late loop missed instead of running them in a burst.
#include <gtest/gtest.h>

#include "service/update_clock.hpp"

namespace tma::service {
namespace {

using namespace std::chrono;

TEST(UpdateClock, TicksAreAtAbsoluteTimesSoSolveTimesDoNotAccumulate) {
  const auto start = steady_clock::now();
  UpdateClock clock(milliseconds(100), start);
  for (std::uint64_t k = 0; k < 50; ++k) {
    // The loop asks a little after each tick (its solve took 73 ms): the ticks stay put.
    const auto asked = k == 0 ? start : clock.at(k - 1) + milliseconds(73);
    const UpdateClock::Tick t = clock.next(asked);
    EXPECT_EQ(t.index, k);
    EXPECT_EQ(t.at, start + milliseconds(100) * static_cast<int>(k));
    EXPECT_EQ(t.skipped, 0u);
  }
}

TEST(UpdateClock, ALateLoopSkipsTheMissedTicksAndCountsThem) {
  const auto start = steady_clock::now();
  UpdateClock clock(milliseconds(100), start);
  EXPECT_EQ(clock.next(start).index, 0u);
  const UpdateClock::Tick t = clock.next(start + milliseconds(350));  // ticks 1..3 are past
  EXPECT_EQ(t.index, 4u);
  EXPECT_EQ(t.at, start + milliseconds(400));
  EXPECT_EQ(t.skipped, 3u);
  EXPECT_EQ(clock.next(start + milliseconds(401)).index, 5u);
  EXPECT_EQ(clock.skipped_total(), 3u);
}

TEST(UpdateClock, ScaledPeriodOfAnAcceleratedClock) {
  // 10 s interval at rate 40: 250 ms of wall time per update.
  const auto start = steady_clock::now();
  UpdateClock clock(duration_cast<nanoseconds>(duration<double>(10.0 / 40.0)), start);
  EXPECT_EQ(clock.at(4) - start, seconds(1));
}

}  // namespace
}  // namespace tma::service
