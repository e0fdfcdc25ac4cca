// The study's windows (src/adapters/refly/study_windows.hpp) on synthetic concurrency series
// with a known answer, and the series itself from synthetic passages.
#include <gtest/gtest.h>

#include "adapters/refly/concurrency.hpp"
#include "adapters/refly/study_windows.hpp"

namespace tma::refly {
namespace {

/// 300 minutes of 6 aircraft, with runs of other values set on [from, to) minutes.
ConcurrencySeries series_with(std::initializer_list<std::tuple<int, int, int>> runs) {
  ConcurrencySeries s;
  s.from_s = 1'600'000'200;  // any start: windows are returned in UTC seconds from it
  s.bin_s = 60;
  s.active.assign(300, 6);
  for (const auto& [from, to, v] : runs) {
    for (int k = from; k < to; ++k) s.active[static_cast<std::size_t>(k)] = v;
  }
  return s;
}

TEST(StudyWindows, SyntheticSeriesHasItsKnownAnswer) {
  // Busy: 12 on [100, 160) is the busiest hour; 10 on [250, 290) the next that does not
  // overlap it, first reached at 230 (ties keep the earliest). Quiet (< 5 everywhere): 3 on
  // [200, 230) carries the most traffic, then 2 on [20, 60) from its first start.
  const ConcurrencySeries s = series_with({{100, 160, 12}, {250, 290, 10}, {200, 230, 3}, {20, 60, 2}});
  const std::vector<StudyWindow> w = choose_windows(s, WindowChoiceSettings{});
  ASSERT_EQ(w.size(), 4u);
  const struct {
    WindowKind kind;
    int rank, first, bins, peak;
    double mean;
  } expected[4] = {{WindowKind::Quiet, 1, 200, 30, 3, 3.0},
                   {WindowKind::Busy, 1, 100, 60, 12, 12.0},
                   {WindowKind::Quiet, 2, 20, 30, 2, 2.0},
                   {WindowKind::Busy, 2, 230, 60, 10, (20 * 6 + 40 * 10) / 60.0}};
  for (int i = 0; i < 4; ++i) {
    SCOPED_TRACE(w[i].label());
    EXPECT_EQ(w[i].kind, expected[i].kind);
    EXPECT_EQ(w[i].rank, expected[i].rank);
    EXPECT_EQ(w[i].first_bin, expected[i].first);
    EXPECT_EQ(w[i].bins, expected[i].bins);
    EXPECT_EQ(w[i].peak_active, expected[i].peak);
    EXPECT_DOUBLE_EQ(w[i].mean_active, expected[i].mean);
    EXPECT_DOUBLE_EQ(w[i].from_s, s.from_s + 60.0 * expected[i].first);
    EXPECT_DOUBLE_EQ(w[i].to_s, s.from_s + 60.0 * (expected[i].first + expected[i].bins));
    EXPECT_FALSE(w[i].why.empty());
  }
  EXPECT_NE(w[0].why.find("fewer than 5"), std::string::npos) << w[0].why;
  EXPECT_NE(w[1].why.find("most aircraft"), std::string::npos) << w[1].why;
}

TEST(StudyWindows, LengthsAndCountsAreOptions) {
  const ConcurrencySeries s = series_with({{100, 160, 12}, {200, 230, 3}});
  WindowChoiceSettings c;
  c.quiet_minutes = 20;
  c.busy_minutes = 20;
  c.quiet_count = 1;
  c.busy_count = 1;
  const std::vector<StudyWindow> w = choose_windows(s, c);
  ASSERT_EQ(w.size(), 2u);
  EXPECT_EQ(w[0].kind, WindowKind::Quiet);
  EXPECT_EQ(w[0].first_bin, 200);  // all of [200, 220) .. [210, 230) tie: the earliest
  EXPECT_EQ(w[0].bins, 20);
  EXPECT_EQ(w[1].kind, WindowKind::Busy);
  EXPECT_EQ(w[1].first_bin, 100);
  EXPECT_EQ(w[1].bins, 20);
}

TEST(StudyWindows, NoLowDensityWindowFallsBackAndSaysSo) {
  const ConcurrencySeries s = series_with({{100, 160, 12}, {170, 200, 5}});
  WindowChoiceSettings c;
  c.busy_count = 1;
  c.quiet_count = 1;
  const std::vector<StudyWindow> w = choose_windows(s, c);
  ASSERT_EQ(w.size(), 2u);
  EXPECT_EQ(w[0].kind, WindowKind::Quiet);
  EXPECT_EQ(w[0].first_bin, 170);  // the least loaded (5 everywhere), not overlapping the busy hour
  EXPECT_NE(w[0].why.find("no free"), std::string::npos) << w[0].why;
}

TEST(StudyWindows, ASeriesShorterThanAWindowGivesNone) {
  ConcurrencySeries s;
  s.active.assign(20, 3);
  EXPECT_TRUE(choose_windows(s, WindowChoiceSettings{}).empty());
}

traffic::TmaPassage passage(double entry_s, double exit_s) {
  traffic::TmaPassage p;
  p.entry_time_s = entry_s;
  p.exit_time_s = exit_s;
  return p;
}

TEST(Concurrency, CountsFlightsActiveInEachMinute) {
  // Active in a bin: exit >= bin start and entry < bin end (a re-flown window's rule).
  const std::vector<traffic::TmaPassage> ps = {passage(30, 150), passage(60, 60), passage(200, 400), passage(-500, 10)};
  const ConcurrencySeries c = concurrency(ps, 0, 300);
  ASSERT_EQ(c.active.size(), 5u);
  EXPECT_EQ(c.active, (std::vector<int>{2, 2, 1, 1, 1}));
  EXPECT_EQ(concurrency(ps, 0, 299).active.size(), 4u);  // a last partial bin is dropped
}

TEST(Concurrency, BusiestDayIsThe24HoursWithTheMostEntries) {
  constexpr double kDay = 86400, kHour = 3600, base = 18'000 * kDay;
  std::vector<traffic::TmaPassage> ps = {passage(base - 3 * kDay, base - 3 * kDay + 60)};  // a stray track
  // 20 entries over 23.75 h from 08:00: only the 24 h from 08:00 hold them all.
  for (int i = 0; i < 20; ++i) ps.push_back(passage(base + 8 * kHour + i * 4500, base + 8 * kHour + i * 4500 + 600));
  EXPECT_DOUBLE_EQ(busiest_day_start_s(ps), base + 8 * kHour);
  EXPECT_THROW(busiest_day_start_s({}), std::invalid_argument);
}

} // namespace
} // namespace tma::refly
