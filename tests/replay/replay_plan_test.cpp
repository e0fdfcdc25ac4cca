// Which flights and samples a replay of a window publishes (no DDS): window selection,
// interpolation to the interval, the recorded sampling, disposal times, and what is left out.
#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "adapters/replay/replay_ids.hpp"
#include "adapters/replay/replay_plan.hpp"
#include "replay_test_passages.hpp"

namespace tma::replay {
namespace {

using test::kT0;
using test::passage;
using traffic::TrackRole;

double mass_of(const std::string&, Role role) { return role == Role::Departure ? 78000.0 : 62500.0; }

ReplaySettings window(double from_s, double to_s) {
  ReplaySettings s;
  s.window.from_s = from_s;
  s.window.to_s = to_s;
  return s;
}

const ReplayFlight* find(const ReplayPlan& plan, const std::string& id) {
  for (const ReplayFlight& f : plan.flights) {
    if (f.flight_id == id) return &f;
  }
  return nullptr;
}

TEST(ReplayPlan, TakesTheFlightsInTheTmaDuringTheWindow) {
  const std::vector<traffic::TmaPassage> passages{
      passage("before", TrackRole::Arrival, kT0 - 900, kT0 - 60),   // gone before the window
      passage("across", TrackRole::Arrival, kT0 - 300, kT0 + 300),  // entered before, leaves inside
      passage("inside", TrackRole::Departure, kT0 + 600, kT0 + 900),
      passage("late", TrackRole::Arrival, kT0 + 3000, kT0 + 3900),  // still in the TMA at the end
      passage("after", TrackRole::Arrival, kT0 + 3600, kT0 + 4000), // enters at the window's end
  };
  const ReplayPlan plan = plan_replay(passages, window(kT0, kT0 + 3600), mass_of);
  std::set<std::string> ids;
  for (const ReplayFlight& f : plan.flights) ids.insert(f.flight_id);
  EXPECT_EQ(ids, (std::set<std::string>{"across", "inside", "late"}));
  EXPECT_EQ(plan.counts.passages_in_window, 3u);
  for (const ReplayFlight& f : plan.flights) {
    for (const ReplaySample& s : f.samples) {
      EXPECT_GE(s.time_s, kT0) << f.flight_id;
      EXPECT_LT(s.time_s, kT0 + 3600) << f.flight_id;
    }
  }
  // Cut by the window: "across" from 17:00:00 to its exit, "late" from its entry to 17:59:50.
  EXPECT_EQ(find(plan, "across")->samples.front().time_s, kT0);
  EXPECT_EQ(find(plan, "across")->samples.back().time_s, kT0 + 300);
  EXPECT_EQ(find(plan, "late")->samples.back().time_s, kT0 + 3590);
}

TEST(ReplayPlan, InterpolatesToTheIntervalOnSharedTicks) {
  // Recorded every 60 s from 17:00:07; the replay publishes at 17:00:10, :20, ... (multiples of
  // 10 s since 1970, the same ticks for every flight).
  const ReplayPlan plan = plan_replay({passage("f", TrackRole::Arrival, kT0 + 7, kT0 + 607)}, window(kT0, kT0 + 3600),
                                      mass_of);
  ASSERT_EQ(plan.flights.size(), 1u);
  const std::vector<ReplaySample>& s = plan.flights[0].samples;
  ASSERT_EQ(s.size(), 60u);  // 17:00:10 to 17:10:00
  for (std::size_t i = 0; i < s.size(); ++i) {
    EXPECT_EQ(s[i].time_s, kT0 + 10.0 * static_cast<double>(i + 1));
    // On the recorded straight line: x = -40 km + 100 m/s since the first point.
    EXPECT_NEAR(s[i].state.x_m, -40000.0 + 100.0 * (s[i].time_s - (kT0 + 7)), 0.01) << i;
    EXPECT_FLOAT_EQ(s[i].state.z_m, 3000.0f);
    EXPECT_FLOAT_EQ(s[i].state.tas_mps, 100.0f);
    EXPECT_FLOAT_EQ(s[i].state.mass_kg, 62500.0f);
  }
  EXPECT_TRUE(s[0].interpolated);
  EXPECT_EQ(plan.counts.samples, 60u);
  // Gone at the tick after its last sample, when a live feed would next have reported it.
  EXPECT_EQ(plan.flights[0].gone_at_s, kT0 + 610);
}

TEST(ReplayPlan, RecordedSamplingKeepsThePointsAndDisposesAtTheExit) {
  ReplaySettings s = window(kT0, kT0 + 3600);
  s.sampling = ReplaySampling::Recorded;
  const ReplayPlan plan = plan_replay({passage("f", TrackRole::Departure, kT0 + 7, kT0 + 607)}, s, mass_of);
  ASSERT_EQ(plan.flights.size(), 1u);
  const ReplayFlight& f = plan.flights[0];
  ASSERT_EQ(f.samples.size(), 11u);
  EXPECT_EQ(f.samples[1].time_s, kT0 + 67);
  EXPECT_FALSE(f.samples[1].interpolated);
  EXPECT_EQ(f.gone_at_s, kT0 + 607);
  EXPECT_FLOAT_EQ(f.samples[0].state.mass_kg, 78000.0f);
}

TEST(ReplayPlan, DisposesTheFlightsStillInTheTmaAtTheWindowsEnd) {
  const ReplayPlan plan = plan_replay({passage("f", TrackRole::Arrival, kT0 + 3000, kT0 + 4000)},
                                      window(kT0, kT0 + 3600), mass_of);
  ASSERT_EQ(plan.flights.size(), 1u);
  EXPECT_EQ(plan.flights[0].gone_at_s, kT0 + 3600);
}

TEST(ReplayPlan, DepartureIntentIsTheBearingOfItsExit) {
  traffic::TmaPassage p = passage("d", TrackRole::Departure, kT0, kT0 + 600);
  p.exit.x_m = 0;
  p.exit.y_m = 50000;  // left the TMA due north
  const ReplayPlan plan = plan_replay({p}, window(kT0, kT0 + 3600), mass_of);
  ASSERT_EQ(plan.flights.size(), 1u);
  EXPECT_NEAR(plan.flights[0].exit_bearing_chi_rad, std::atan2(1.0, 0.0), 1e-12);
  // A departure still inside at the track's end has no known exit.
  p.ends_inside = true;
  EXPECT_TRUE(std::isnan(plan_replay({p}, window(kT0, kT0 + 3600), mass_of).flights[0].exit_bearing_chi_rad));
}

TEST(ReplayPlan, CountsWhatItLeavesOut) {
  traffic::TmaPassage unknown = passage("u", TrackRole::Unknown, kT0, kT0 + 600);
  traffic::TmaPassage incomplete = passage("i", TrackRole::Arrival, kT0, kT0 + 600);
  ReplaySettings s = window(kT0, kT0 + 3600);
  s.sampling = ReplaySampling::Recorded;
  incomplete.track.points[3].tas_mps = traffic::kUnknown;
  incomplete.track.points[3].ground_speed_mps = traffic::kUnknown;  // no speed at all
  traffic::TmaPassage between = passage("b", TrackRole::Arrival, kT0 + 3, kT0 + 3);  // one point
  const ReplayPlan plan = plan_replay({unknown, incomplete, between}, s, mass_of);
  EXPECT_EQ(plan.counts.passages_in_window, 3u);
  EXPECT_EQ(plan.counts.unknown_role, 1u);
  EXPECT_EQ(plan.counts.incomplete_samples, 1u);
  ASSERT_EQ(plan.flights.size(), 2u);
  EXPECT_EQ(plan.counts.samples, 10u + 1u);
  // At interval sampling the one-point flight falls between ticks: nothing to publish.
  s.sampling = ReplaySampling::Interval;
  EXPECT_EQ(plan_replay({between}, s, mass_of).counts.no_samples, 1u);
}

TEST(ReplayPlan, KeepsFeedIdsAndCallsignsWithinTheirBounds) {
  traffic::TmaPassage a = passage("a-flight-id-of-24-chars", TrackRole::Arrival, kT0, kT0 + 600);
  traffic::TmaPassage b = passage("a-flight-id-of-24-chart", TrackRole::Arrival, kT0, kT0 + 600);
  a.track.callsign = "CALLSIGN42";
  b.track.callsign = "UAL1";
  const ReplayPlan plan = plan_replay({a, b}, window(kT0, kT0 + 3600), mass_of);
  ASSERT_EQ(plan.flights.size(), 2u);
  EXPECT_LE(plan.flights[0].id.size(), 11u);
  EXPECT_NE(plan.flights[0].id, plan.flights[1].id);
  EXPECT_EQ(plan.flights[0].callsign, "CALLSIGN");
  EXPECT_EQ(plan.counts.shortened_ids, 2u);
  EXPECT_EQ(plan.counts.cut_callsigns, 1u);
}

TEST(ReplayIds, ShortIdsStayAndCollisionsAreResolved) {
  std::set<std::string> taken;
  EXPECT_EQ(feed_id("1712365867", 16, taken), "1712365867");
  const std::string long_id = "0123456789abcdefXYZ";
  const std::string first = feed_id(long_id, 16, taken);
  EXPECT_EQ(first.size(), 16u);
  EXPECT_EQ(first.substr(0, 10), "0123456789");
  EXPECT_EQ(first[10], '~');
  std::set<std::string> again;
  EXPECT_EQ(feed_id(long_id, 16, again), first);  // stable
  // The same id twice (two data sets merged) still gives two keys.
  EXPECT_NE(feed_id(long_id, 16, taken), first);
  EXPECT_NE(feed_id("1712365867", 16, taken), "1712365867");
}

TEST(ReplayPlan, RejectsANonPositiveInterval) {
  ReplaySettings s = window(kT0, kT0 + 3600);
  s.interval_s = 0;
  EXPECT_THROW(plan_replay({passage("f", TrackRole::Arrival, kT0, kT0 + 600)}, s, mass_of), std::invalid_argument);
}

}  // namespace
}  // namespace tma::replay
