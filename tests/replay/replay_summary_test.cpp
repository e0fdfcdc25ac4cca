// The replay's final account (no DDS): counts by role and the summary lines.
#include <gtest/gtest.h>

#include "adapters/replay/replay_summary.hpp"
#include "replay_test_passages.hpp"

namespace tma::replay {
namespace {

using test::kT0;
using test::passage;
using traffic::TrackRole;

TEST(ReplaySummary, CountsAndPrintsEveryStage) {
  ReplaySettings s;
  s.window.from_s = kT0;
  s.window.to_s = kT0 + 3600;
  const ReplayPlan plan = plan_replay({passage("a", TrackRole::Arrival, kT0, kT0 + 120),
                                       passage("d", TrackRole::Departure, kT0, kT0 + 120),
                                       passage("u", TrackRole::Unknown, kT0, kT0 + 120)},
                                      s, [](const std::string&, Role) { return 60000.0; });
  ReplaySummary sum;
  sum.flights_read = 5;
  sum.records = 100;
  sum.flights_cleaned = 4;
  sum.passages = 3;
  sum.read_rejections.add(traffic::Reject::BadNumber, "f.csv line 3: bad number");
  sum.cleaning_rejections.add(traffic::Reject::HorizontalJump, "a at 17:00: jump");
  sum.cleaning_rejections.add(traffic::Reject::HorizontalJump, "a at 17:01: jump");
  count_plan(plan, sum);
  EXPECT_EQ(sum.flights_planned, 2u);
  EXPECT_EQ(sum.arrivals, 1u);
  EXPECT_EQ(sum.departures, 1u);
  EXPECT_EQ(sum.plan.unknown_role, 1u);
  sum.published.frames = 13;
  sum.published.samples = 26;
  sum.published.disposed = 2;
  sum.published.flights_started = 2;
  sum.published.first_time_s = kT0;
  sum.published.last_time_s = kT0 + 120;
  sum.published.wall_s = 1.5;
  const std::string text = format_summary(sum);
  EXPECT_NE(text.find("5 flights read (100 point records), 4 after cleaning, 3 entered the TMA"), std::string::npos) << text;
  EXPECT_NE(text.find("rejected while reading: bad number 1"), std::string::npos) << text;
  EXPECT_NE(text.find("rejected while cleaning: horizontal jump 2"), std::string::npos) << text;
  EXPECT_NE(text.find("3 flights in the TMA, 2 replayed (1 arrivals, 1 departures); left out: 1 of unknown role"),
            std::string::npos) << text;
  EXPECT_NE(text.find("published: 26 of 26 samples (0 refused) in 13 frames, 2 flights, 2 disposed, "
                      "2020-03-02T17:00:00Z to 2020-03-02T17:02:00Z"),
            std::string::npos) << text;
  EXPECT_NE(text.find("wall time: 1.5 s"), std::string::npos) << text;
  EXPECT_EQ(text.find("stopped early"), std::string::npos) << text;
  sum.published.stopped = true;
  EXPECT_NE(format_summary(sum).find("(stopped early)"), std::string::npos);
}

}  // namespace
}  // namespace tma::replay
