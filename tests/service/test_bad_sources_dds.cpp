// A bad third-party source beside tma-plant (issue 22), over Fast DDS on loopback (own
// domain ids 129-131): samples from the future (one at 1e12 s, and a source whose clock runs
// an hour ahead) and floods of new ids (10,000 in a second and 1,000 a second after it, from
// one source or spread over 50) leave the plant's traffic as without them: all landed or
// left, no separation loss, every aircraft advised by the optimiser every interval; the bad
// samples are rejected and counted for their reason and source, and memory stays bounded.
//
// The suite runs the short mixed scenario (2 arrivals, 2 departures, 20 s each at the test
// clock, 20x). The whole mixed scenario (10 and 10) is the DISABLED_ variants: run them with
// --gtest_also_run_disabled_tests --gtest_filter='*WholeMixed*' (about 2 minutes each).
// WholeMixedFloodFromOneSource's hostile writer holds about 160,000 instances at the end and
// Fast DDS 2.9 took over five minutes to delete it (seen twice, after the plant had finished
// clean): read its outcome from the plant's log, TempDir()/whole_flood1_plant.log.
#include <gtest/gtest.h>

#include <algorithm>
#include <csignal>
#include <fstream>
#include <iostream>
#include <regex>

#include "harness.hpp"
#include "hostile_source.hpp"

namespace tma::testing {
namespace {

using namespace std::chrono_literals;
using Clock = std::chrono::steady_clock;

constexpr double kRate = 20.0;  // config/service/test/advisord.yaml and the plant's --rate

struct Expected {
  std::string scenario;
  std::string solver;  ///< for the service and the plant's model
  int landed = 0;
  int exited = 0;
};
const Expected kShort{source_path("config/service/test/short_mixed.yaml"), source_path("config/service/test/solver.yaml"), 2, 2};
// The whole mixed scenario needs the test profile (config/solver/test.yaml) to land all ten
// in real time; the DDS tests' smaller profile leaves four arrivals airborne at max_steps.
const Expected kWhole{source_path("config/scenarios/mixed.yaml"), source_path("config/solver/test.yaml"), 10, 10};

/// The service's clock in source time, as its status said it, carried on at the rate.
struct ServiceClock {
  double time_s = 0;
  Clock::time_point at;
  double now_s() const { return time_s + kRate * std::chrono::duration<double>(Clock::now() - at).count(); }
};

/// A plausible arrival somewhere in the TMA (none near the plant's traffic needed: they are
/// never advised), id `id`, at source time `t`.
dds::StateMessage bogus(const std::string& id, double t, int n) {
  dds::StateMessage m = flying(id, static_cast<real>(-25000 + (n * 7919) % 50000), static_cast<real>(-25000 + (n * 104729) % 50000));
  m.role = Role::Arrival;
  m.role_code = 0;
  m.time_s = t;
  m.state.z_m = static_cast<real>(3000 + (n % 6000));
  return m;
}

/// Peak resident memory of a process (VmHWM), MiB.
double peak_rss_mib(pid_t pid) {
  std::ifstream f("/proc/" + std::to_string(pid) + "/status");
  std::string line;
  while (std::getline(f, line)) {
    if (line.rfind("VmHWM:", 0) == 0) return std::stod(line.substr(6)) / 1024.0;
  }
  return -1.0;
}

struct Outcome {
  int plant_rc = -1;
  std::string plant_output;
  std::string service_output;
  std::vector<dds::StatusMessage> statuses;
  std::map<std::uint32_t, std::vector<std::string>> advised;
  double service_peak_rss_mib = 0;
  std::uint64_t hostile_written = 0;
  double seconds = 0;
};

/// tma-advisord and tma-plant on `e.scenario`, with a hostile source started once the
/// service advises the plant's first aircraft; `attack` makes its schedule from the
/// service's clock.
using Attack = std::function<HostileSource::Schedule(const ServiceClock&)>;
Outcome run_with(int domain, const Expected& e, int hostile_writers, const Attack& attack, const std::string& name) {
  Outcome o;
  const auto started = Clock::now();
  Display display(domain, 0.5, "tma_advisories_recorder");
  auto advisord = start_advisord(domain, name + "_advisord", {"--solver", e.solver});
  auto plant = start_plant(domain, e.scenario, name + "_plant", {"--rate", "20", "--solver", e.solver});
  // The attack starts a few updates into the run (a source heard at start-up is trusted at
  // once: see source_book.hpp).
  EXPECT_TRUE(display.status.wait_until(
      [](const auto& v) { return v.size() >= 3 && v.back().active_aircraft > 0; }, 30s)) << advisord->output();
  ServiceClock clock{display.status.items().back().picture_time_s, Clock::now()};
  std::unique_ptr<HostileSource> hostile;
  if (hostile_writers > 0) {
    hostile = std::make_unique<HostileSource>(domain, hostile_writers, attack(clock));
    EXPECT_TRUE(hostile->wait_for_service(10s));
  }
  const std::optional<int> plant_rc = plant->wait_for_exit(600s);
  o.plant_output = plant->output();
  EXPECT_TRUE(plant_rc) << "tma-plant did not finish\n" << o.plant_output;
  o.plant_rc = plant_rc.value_or(-1);
  if (hostile) o.hostile_written = hostile->written();
  o.service_peak_rss_mib = peak_rss_mib(advisord->pid());
  // The service goes first: deleting fifty writers of thousands of instances each, at the
  // hostile thread's low priority, while the service was still matched and taking their
  // unregistrations, took over two minutes on a loaded machine (seen twice).
  advisord->signal(SIGINT);
  EXPECT_TRUE(advisord->wait_for_exit(20s)) << advisord->output();
  const auto teardown = Clock::now();
  hostile.reset();
  std::cout << "hostile source deleted in " << std::chrono::duration<double>(Clock::now() - teardown).count() << " s\n";
  o.service_output = advisord->output();
  o.statuses = display.status.items();
  o.advised = display.advised_per_update();
  o.seconds = std::chrono::duration<double>(Clock::now() - started).count();
  return o;
}

int unadvised_steps(const std::string& plant_output) {
  std::smatch m;
  return std::regex_search(plant_output, m, std::regex("(\\d+) aircraft-steps flown without an advisory"))
             ? std::stoi(m[1].str()) : -1;
}

/// The plant's traffic as without a bad source: all landed or left, no loss (its exit code),
/// and every aircraft advised by the optimiser in every update; only real ids advised.
void expect_traffic_unharmed(const Outcome& o, const Expected& e, const std::string& bogus_prefix,
                             int unadvised_allowed = 4) {
  EXPECT_EQ(o.plant_rc, 0) << o.plant_output << "\n--- tma-advisord ---\n" << o.service_output;
  const std::string total = "total: " + std::to_string(e.landed) + " landed, " + std::to_string(e.exited) + " exited, 0 failed";
  EXPECT_NE(o.plant_output.find(total), std::string::npos) << o.plant_output;
  // As in ClosedLoopDds.RealTimeLoop...: a newly entered aircraft may miss the update it
  // entered in on a loaded machine; none may go unadvised for longer.
  const int unadvised = unadvised_steps(o.plant_output);
  EXPECT_GE(unadvised, 0);
  EXPECT_LE(unadvised, unadvised_allowed) << o.plant_output;
  int with_traffic = 0, all_solved = 0;
  std::uint32_t last_update = 0;
  for (const dds::StatusMessage& s : o.statuses) last_update = std::max(last_update, s.update);
  for (const dds::StatusMessage& s : o.statuses) {
    EXPECT_EQ(s.held_over_capacity, 0) << "update " << s.update;
    if (s.active_aircraft == 0 || s.update == last_update) continue;
    ++with_traffic;
    all_solved += s.solved_advisories == s.active_aircraft ? 1 : 0;
    const auto it = o.advised.find(s.update);
    ASSERT_NE(it, o.advised.end()) << "no advisory at all in update " << s.update;
    EXPECT_EQ(static_cast<int>(it->second.size()), s.active_aircraft) << "update " << s.update;
    for (const std::string& id : it->second) EXPECT_NE(id.rfind(bogus_prefix, 0), 0u) << id << " advised";
  }
  EXPECT_GE(with_traffic, 30);
  // Solved for everyone in (nearly) every update: a solve that misses its deadline on a
  // loaded 2-core machine gives flagged fallbacks (ServiceRobustness tests those).
  EXPECT_GE(all_solved, with_traffic * 9 / 10) << all_solved << " of " << with_traffic;
  std::smatch m;
  const std::string printed =
      std::regex_search(o.plant_output, m, std::regex("total: [^;]*; [^;]*; separation losses \\d+")) ? m[0].str() : "?";
  int coasting = 0;  // aircraft-updates advised while coasting (Track::coasting)
  for (const dds::StatusMessage& s : o.statuses) coasting += s.coasting_aircraft;
  std::cout << "plant: " << printed << ", " << unadvised << " aircraft-steps unadvised; " << all_solved << " of "
            << with_traffic << " updates solved for every aircraft; " << coasting
            << " aircraft-updates coasting; service peak RSS " << o.service_peak_rss_mib << " MiB; " << o.seconds
            << " s\n";
}

void print_rejections(const dds::StatusMessage& s, std::uint64_t written) {
  const dds::RejectionCounts& r = s.rejected;
  std::cout << "hostile samples written " << written << "; rejected: future " << r.future << ", source_limit "
            << r.source_limit << ", stale " << r.stale << ", other_source " << r.other_source << ", implausible "
            << r.implausible << "; dds refused " << s.dds_rejected_samples << ", lost " << s.dds_lost_samples
            << "; sources " << s.sources << " (" << s.sources_over_limit << " over limit), unadvised aircraft "
            << s.unadvised_aircraft << "\n";
}

/// One writer sends a single sample at 1e12 s; another is a source whose clock runs an hour
/// ahead, two aircraft every interval.
Attack future_samples() {
  return [](const ServiceClock& clock) -> HostileSource::Schedule {
    return [clock](int ms, const auto& write) {
      if (ms == 0) write(0, bogus("FUTURE", 1e12, 1));
      if (ms % 500 == 0) {
        write(1, bogus("AHEAD1", clock.now_s() + 3600.0, 2));
        write(1, bogus("AHEAD2", clock.now_s() + 3600.0, 3));
      }
    };
  };
}

/// 10,000 new ids in the first second, then 1,000 a second, spread over `writers`, each with
/// the service's own clock (so only the limits can stop them).
Attack flood(int writers) {
  return [writers](const ServiceClock& clock) -> HostileSource::Schedule {
    return [clock, writers, n = 0](int ms, const auto& write) mutable {
      const int per_ms = ms < 1000 ? 10 : 1;
      for (int i = 0; i < per_ms; ++i, ++n) {
        char id[16];
        std::snprintf(id, sizeof id, "FL%06d", n);
        write(n % writers, bogus(id, clock.now_s(), n));
      }
    };
  };
}

void future_test(int domain, const Expected& e, const std::string& name) {
  const Outcome o = run_with(domain, e, 2, future_samples(), name);
  expect_traffic_unharmed(o, e, "AHEAD");
  for (const auto& [update, ids] : o.advised) {
    for (const std::string& id : ids) EXPECT_NE(id, "FUTURE") << "update " << update;
  }
  ASSERT_FALSE(o.statuses.empty());
  const dds::StatusMessage& last = o.statuses.back();
  print_rejections(last, o.hostile_written);
  // Every bad sample is future; none of the plant's is stale; the clock is the plant's.
  // (A sample written before the service matched may be replaced in the writer: KEEP_LAST 1.)
  EXPECT_GE(last.rejected.future + 6, o.hostile_written) << "written " << o.hostile_written;
  EXPECT_EQ(last.rejected.stale, 0u);
  for (const dds::StatusMessage& s : o.statuses) EXPECT_LT(s.picture_time_s, 1e5) << "update " << s.update;
}

void flood_test(int domain, const Expected& e, int writers, const std::string& name) {
  const Outcome o = run_with(domain, e, writers, flood(writers), name);
  // The hostile writers run in this process on the same 2 cores as the service, the plant
  // and the solver: with 50 of them, an advisory now and then reaches the plant after its
  // step (the service's status says every aircraft was solved in time). Measured: 0 to 6.
  expect_traffic_unharmed(o, e, "FL", writers > 1 ? 8 : 4);
  ASSERT_FALSE(o.statuses.empty());
  const dds::StatusMessage& last = o.statuses.back();
  print_rejections(last, o.hostile_written);
  EXPECT_GE(o.hostile_written, 10000u);
  // Every flooding source that got past its limit is counted while it is over. How many do
  // depends on how much of the flood reaches the service (above): 33 to 50 of the 50 at the
  // last status on this kind of machine, so the property is that most of them are cut, at
  // the most at once over the run; that each one cut holds no more than its limit is
  // checked below.
  int most_over = 0;
  for (const dds::StatusMessage& s : o.statuses) most_over = std::max(most_over, s.sources_over_limit);
  std::cout << "sources over their limit: at most " << most_over << " at once, " << last.sources_over_limit
            << " at the last status\n";
  EXPECT_LE(most_over, writers);
  EXPECT_GE(most_over, (writers + 1) / 2);
  // Each flooding source holds at most its 200 aircraft (picture.sources.max_aircraft) and
  // the ids beyond were rejected for its limits. How many of the flood's samples reach the
  // service at all depends on the machine (the hostile participant runs at nice 10 beside
  // the service on 2 cores; the reader is recreated under it): 32 % to over 50 % measured,
  // on the CI machine too, so the property is the limit, not a share of what was written.
  int flooding_sources_seen = 0;
  for (const dds::SourceStatusMessage& src : last.source_status) {
    if (!src.over_limit) continue;
    ++flooding_sources_seen;
    EXPECT_LE(src.aircraft, 200u) << src.source;
    EXPECT_GT(src.over_limit_rejected, 0u) << src.source;
  }
  EXPECT_GE(flooding_sources_seen, std::min(writers, 15));  // the status lists the 16 with most rejections
  EXPECT_GT(last.rejected.source_limit, static_cast<std::uint32_t>(writers));
  std::cout << "of " << o.hostile_written << " flood samples written, " << last.rejected.source_limit + last.rejected.stale
            << " reached the service and were rejected (source limit or stale)\n";
  EXPECT_LT(o.service_peak_rss_mib, 256.0);
}

TEST(BadSourcesDds, SamplesFromTheFutureLeaveThePlantsTrafficAsWithoutThem) { future_test(129, kShort, "future"); }
TEST(BadSourcesDds, AFloodOfIdsFromOneSourceIsCutAtItsLimitAndNoRealAircraftIsMissed) {
  flood_test(130, kShort, 1, "flood1");
}
// Fifty writers, each trickling new ids within its rate (their samples reach the service in
// bursts and trickles on two shared cores): the ids never heard twice are not advised
// (Track::unconfirmed), and those arriving late spend the rate (SourceBook::rejected).
TEST(BadSourcesDds, AFloodSpreadOverFiftySourcesIsCutAtTheirLimits) { flood_test(131, kShort, 50, "flood50"); }

TEST(BadSourcesDds, DISABLED_WholeMixedNoBadSource) {
  const Outcome o = run_with(132, kWhole, 0, {}, "whole_baseline");
  expect_traffic_unharmed(o, kWhole, "none");
  print_rejections(o.statuses.back(), 0);
}
TEST(BadSourcesDds, DISABLED_WholeMixedSamplesFromTheFuture) { future_test(132, kWhole, "whole_future"); }
TEST(BadSourcesDds, DISABLED_WholeMixedFloodFromOneSource) { flood_test(132, kWhole, 1, "whole_flood1"); }
TEST(BadSourcesDds, DISABLED_WholeMixedFloodOverFiftySources) { flood_test(132, kWhole, 50, "whole_flood50"); }

}  // namespace
}  // namespace tma::testing
