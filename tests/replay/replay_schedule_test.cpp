// When a replay publishes what (no DDS): frames in time order, every flight's samples on
// shared ticks, disposals after the last sample, and drift-free wall-clock offsets.
#include <gtest/gtest.h>

#include "adapters/replay/replay_plan.hpp"
#include "adapters/replay/replay_schedule.hpp"
#include "replay_test_passages.hpp"

namespace tma::replay {
namespace {

using test::kT0;
using test::passage;
using traffic::TrackRole;

ReplayPlan two_flights() {
  ReplaySettings s;
  s.window.from_s = kT0;
  s.window.to_s = kT0 + 3600;
  return plan_replay({passage("a", TrackRole::Arrival, kT0, kT0 + 120), passage("b", TrackRole::Departure, kT0 + 60, kT0 + 300)},
                     s, [](const std::string&, Role) { return 60000.0; });
}

TEST(ReplaySchedule, OneFrameEveryIntervalWithEveryActiveFlight) {
  const ReplayPlan plan = two_flights();
  const std::vector<ReplayFrame> frames = schedule_replay(plan.flights);
  // a: 17:00:00-17:02:00 (13 ticks), b: 17:01:00-17:05:00 (25 ticks), b gone at 17:05:10.
  ASSERT_EQ(frames.size(), 32u);
  for (std::size_t i = 0; i < frames.size(); ++i) {
    EXPECT_EQ(frames[i].time_s, kT0 + 10.0 * static_cast<double>(i));
    if (i > 0) {
      EXPECT_GT(frames[i].time_s, frames[i - 1].time_s);
    }
  }
  EXPECT_EQ(frames[0].samples.size(), 1u);
  EXPECT_EQ(frames[6].samples.size(), 2u);   // 17:01:00: both
  EXPECT_EQ(frames[12].samples.size(), 2u);  // 17:02:00: a's last
  ASSERT_EQ(frames[13].gone.size(), 1u);     // 17:02:10: a gone
  EXPECT_EQ(frames[13].gone[0], 0u);
  EXPECT_TRUE(frames[31].samples.empty());   // 17:05:10: b gone, nothing else
  ASSERT_EQ(frames[31].gone.size(), 1u);
  std::size_t samples = 0, gone = 0;
  for (const ReplayFrame& f : frames) {
    samples += f.samples.size();
    gone += f.gone.size();
    for (const SampleRef& r : f.samples) EXPECT_EQ(plan.flights[r.flight].samples[r.sample].time_s, f.time_s);
  }
  EXPECT_EQ(samples, plan.counts.samples);
  EXPECT_EQ(gone, plan.flights.size());
}

TEST(ReplaySchedule, WallOffsetsScaleByTheRateFromOneStart) {
  using std::chrono::nanoseconds;
  EXPECT_EQ(wall_offset(kT0, kT0, 20.0), nanoseconds(0));
  EXPECT_EQ(wall_offset(kT0 + 10, kT0, 20.0), nanoseconds(500000000));
  EXPECT_EQ(wall_offset(kT0 + 10, kT0, 1.0), nanoseconds(10000000000));
  // Frame k's deadline comes from k itself, not from k - 1 plus an interval: an hour at 1000x
  // ends at exactly 3.6 s.
  EXPECT_EQ(wall_offset(kT0 + 3600, kT0, 1000.0), nanoseconds(3600000000));
}

}  // namespace
}  // namespace tma::replay
