// Shadow mode (domains 144-145): tma-advisord (config/service/shadow_ksfo.yaml, CPU) fed by
// tma-replay on the SFO day, both 20 times faster than real time, publishes an advisory for
// every aircraft the replay has in the TMA at every interval. Fallbacks count only because
// they are flagged; the test prints how many there were and how many deadlines were met.
#include <gtest/gtest.h>

#include <csignal>
#include <iostream>
#include <map>
#include <set>

#include "adapters/dds/domain.hpp"
#include "adapters/dds/endpoints.hpp"
#include "adapters/replay/replay_plan.hpp"
#include "adapters/replay/replay_schedule.hpp"
#include "adapters/traffic/recorded_traffic.hpp"
#include "inbox.hpp"
#include "replay_process.hpp"

namespace tma::testing {
namespace {

using namespace std::chrono_literals;

/// A controller display: advisories and status.
class ShadowDisplay {
 public:
  explicit ShadowDisplay(int domain) {
    domain_ = test_domain(domain, "test-shadow-display");
    dds::ReaderHandlers<dds::AdvisoryMessage> ah;
    ah.on_sample = [this](dds::AdvisoryMessage&& a) { advisories.push(std::move(a)); };
    advisories_ = std::make_unique<dds::Reader<dds::AdvisoryMessage>>(
        *domain_, "tma/advisories", dds::EndpointQos{"tma_advisories_reader", std::nullopt}, ah);
    dds::ReaderHandlers<dds::StatusMessage> sh;
    sh.on_sample = [this](dds::StatusMessage&& m) { status.push(std::move(m)); };
    status_ = std::make_unique<dds::Reader<dds::StatusMessage>>(
        *domain_, "tma/service_status", dds::EndpointQos{"tma_status_reader", std::nullopt}, sh);
  }
  ~ShadowDisplay() {
    status_.reset();
    advisories_.reset();
    domain_.reset();
  }
  Inbox<dds::AdvisoryMessage> advisories;
  Inbox<dds::StatusMessage> status;

 private:
  std::unique_ptr<dds::Domain> domain_;
  std::unique_ptr<dds::Reader<dds::AdvisoryMessage>> advisories_;
  std::unique_ptr<dds::Reader<dds::StatusMessage>> status_;
};

/// The aircraft the replay has in the TMA at each tick (its own plan, computed here).
std::map<double, std::set<std::string>> replayed_ticks(double from_s, double to_s) {
  traffic::DatasetSpec d;
  d.path = shared_data("sfo-swim-2020-03-02");
  d.airport_icao = "KSFO";
  traffic::AirportOptions ao;
  ao.arrival_runway = "28L";
  ao.departure_runway = "1R";
  ao.tma_radius_m = 50000;
  const traffic::RecordedTraffic t =
      traffic::load_recorded_traffic(d, shared_data("airports/ourairports-runways.csv"), ao, traffic::CleaningSettings{});
  replay::ReplaySettings s;
  s.window.from_s = from_s;
  s.window.to_s = to_s;
  const replay::ReplayPlan plan = replay::plan_replay(t.passages, s, [](const std::string&, Role) { return 60000.0; });
  std::map<double, std::set<std::string>> ticks;
  for (const replay::ReplayFrame& f : replay::schedule_replay(plan.flights)) {
    for (const replay::SampleRef& r : f.samples) ticks[f.time_s].insert(plan.flights[r.flight].id);
  }
  return ticks;
}

struct ShadowFigures {
  int ticks = 0;                ///< intervals with aircraft in the TMA
  int ticks_advised = 0;        ///< ... with one update whose advisories cover all of them
  long aircraft_intervals = 0;  ///< sum over ticks of the aircraft in the TMA
  long advised = 0;             ///< ... of them with an advisory in that interval's update
  long solved = 0;
  long fallbacks = 0;           ///< flagged, counted among `advised`
  long unflagged_fallbacks = 0; ///< a plan not solved in its update without the fallback flag
  int updates = 0;
  int deadlines_met = 0;
  int stopped_early = 0;        ///< updates the anytime optimiser cut at its budget
  int min_iterations = 0;       ///< fewest iterations of an update with traffic
  int status_mismatches = 0;    ///< updates whose status says advisories != active aircraft
  double solve_ms_max = 0;
  double wall_s = 0;
};

ShadowFigures run_shadow(int domain, double from_s, double to_s, double rate) {
  const std::map<double, std::set<std::string>> ticks = replayed_ticks(from_s, to_s);
  const auto start = std::chrono::steady_clock::now();
  auto advisord = std::make_unique<ChildProcess>(
      std::vector<std::string>{TMA_ADVISORD_EXE, source_file("config/service/shadow_ksfo.yaml"), "--domain",
                               std::to_string(domain), "--rate", std::to_string(rate), "--threads", "2", "--quiet"},
      ::testing::TempDir() + "shadow_advisord.log");
  ShadowDisplay display(domain);
  auto replay = start_replay(domain, from_s, to_s, rate, "shadow_replay");
  const auto limit = std::chrono::duration_cast<std::chrono::milliseconds>(std::chrono::duration<double>((to_s - from_s) / rate + 60.0));
  const std::optional<int> replay_rc = replay->wait_for_exit(limit);
  EXPECT_TRUE(replay_rc) << "tma-replay did not finish\n" << replay->output();
  if (replay_rc) {
    EXPECT_EQ(*replay_rc, 0) << replay->output();
  }
  std::this_thread::sleep_for(std::chrono::duration<double>(2 * 10.0 / rate));  // the last update
  advisord->signal(SIGINT);
  const std::optional<int> adv_rc = advisord->wait_for_exit(15s);
  EXPECT_TRUE(adv_rc) << "tma-advisord did not stop on SIGINT\n" << advisord->output();
  if (adv_rc) {
    EXPECT_EQ(*adv_rc, 0) << advisord->output();
  }

  ShadowFigures f;
  f.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::map<double, std::vector<dds::StatusMessage>> by_picture_time;
  for (const dds::StatusMessage& s : display.status.items()) {
    ++f.updates;
    f.deadlines_met += s.deadline_met;
    f.status_mismatches += s.advisories != s.active_aircraft;
    f.solve_ms_max = std::max(f.solve_ms_max, s.solve_ms);
    if (s.active_aircraft == 0) continue;
    f.stopped_early += s.stopped_early;
    f.min_iterations = by_picture_time.empty() ? s.iterations : std::min(f.min_iterations, s.iterations);
    by_picture_time[s.picture_time_s].push_back(s);
  }
  std::map<std::uint32_t, std::map<std::string, dds::AdvisoryMessage>> by_update;
  for (dds::AdvisoryMessage& a : display.advisories.items()) {
    const bool fallback = a.plan_source != dds::PlanSource::Solved;
    f.unflagged_fallbacks += fallback && !a.flags.fallback;
    by_update[a.update][a.id] = std::move(a);
  }
  for (const auto& [time_s, ids] : ticks) {
    ++f.ticks;
    f.aircraft_intervals += static_cast<long>(ids.size());
    const auto st = by_picture_time.find(time_s);
    // Exactly one update solved this tick's picture: none would be an interval without
    // advice, two a tick advised twice (the loop would have skipped another).
    if (st == by_picture_time.end() || st->second.size() != 1) continue;
    const std::map<std::string, dds::AdvisoryMessage>& advised = by_update[st->second.front().update];
    long here = 0;
    for (const std::string& id : ids) {
      const auto a = advised.find(id);
      if (a == advised.end()) continue;
      ++here;
      (a->second.flags.fallback ? f.fallbacks : f.solved)++;
    }
    f.advised += here;
    f.ticks_advised += here == static_cast<long>(ids.size());
  }
  std::cout << "shadow mode " << (to_s - from_s) / 60 << " min at " << rate << "x: " << f.ticks << " intervals, "
            << f.aircraft_intervals << " aircraft-intervals, " << f.advised << " advised (" << f.solved << " solved, "
            << f.fallbacks << " flagged fallbacks), " << f.ticks_advised << " intervals fully advised; " << f.updates
            << " updates, deadline met in " << f.deadlines_met << ", stopped at the budget in " << f.stopped_early
            << ", fewest iterations " << f.min_iterations << ", max solve " << f.solve_ms_max << " ms; wall "
            << f.wall_s << " s\n"
            << replay->output();
  return f;
}

void expect_every_aircraft_advised_every_interval(const ShadowFigures& f) {
  EXPECT_GT(f.ticks, 0);
  EXPECT_EQ(f.ticks_advised, f.ticks);
  EXPECT_EQ(f.advised, f.aircraft_intervals);
  EXPECT_EQ(f.unflagged_fallbacks, 0);
  EXPECT_EQ(f.status_mismatches, 0);
  // Fallbacks are honest advice but not the optimiser's: most must be solved, or the profile
  // no longer fits this machine and the test would pass on "hold" alone.
  EXPECT_GE(f.solved, f.aircraft_intervals * 9 / 10);
}

TEST(ShadowMode, TenMinutesOfTheBusiestHourAdviseEveryAircraftEveryInterval) {
  const ShadowFigures f = run_shadow(144, kBusyHourStartS, kBusyHourStartS + 600, 20.0);
  expect_every_aircraft_advised_every_interval(f);
  EXPECT_GE(f.ticks, 60);
}

// The acceptance, the whole busiest hour (360 intervals): about 3 minutes at 20x, so
// not in the default suite; run it with
// --gtest_also_run_disabled_tests --gtest_filter='*WholeHour*'.
TEST(ShadowMode, DISABLED_WholeHourAdvisesEveryAircraftEveryInterval) {
  const ShadowFigures f = run_shadow(145, kBusyHourStartS, kBusyHourStartS + 3600, 20.0);
  expect_every_aircraft_advised_every_interval(f);
  EXPECT_EQ(f.ticks, 360);
}

}  // namespace
}  // namespace tma::testing
