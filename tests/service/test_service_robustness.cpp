// tma-advisord against a source of its own (the test, over Fast DDS on loopback, own domain
// ids 123-125): bad samples are rejected and counted while everyone else keeps being
// advised, an unknown type is advised on a flagged surrogate, a budget too small yields
// flagged fallbacks (never a missing advisory), and a killed service that is restarted
// resumes within one interval.
#include <gtest/gtest.h>

#include <algorithm>
#include <csignal>
#include <limits>
#include <set>

#include "harness.hpp"

namespace tma::testing {
namespace {

using namespace std::chrono_literals;
using Clock = std::chrono::steady_clock;

constexpr auto kInterval = 500ms;  // config/service/test/advisord.yaml: 10 s at rate 20

bool has_status_after(const std::vector<dds::StatusMessage>& v, std::uint32_t updates) {
  return v.size() >= updates;
}

TEST(ServiceRobustness, BadSamplesAreRejectedAndCountedWhileEveryoneElseKeepsBeingAdvised) {
  const int domain = 123;
  Display display(domain);
  auto advisord = start_advisord(domain, "bad_samples_advisord");
  ASSERT_TRUE(display.states().wait_for_readers(1, 20s)) << advisord->output();
  const real nan = std::numeric_limits<real>::quiet_NaN();
  StraightSource source(display,
                        {flying("GOOD1", -20000.0f, 0.0f), flying("GOOD2", 0.0f, 15000.0f),
                         flying("UNK1", 0.0f, -15000.0f, "ZZZZ"), flying("NANPOS", 10000.0f, 0.0f)},
                        kInterval, [nan](int k, dds::StateMessage& m) {
                          if (m.id == "NANPOS") m.state.x_m = nan;                    // never valid
                          if (m.id == "GOOD1" && k == 3) m.state.mass_kg = -5.0f;     // negative mass
                          if (m.id == "GOOD1" && k == 5) m.callsign = "IMPOSTR";      // second callsign
                          if (m.id == "GOOD2" && k == 4) m.time_s -= 25.0;            // time going backwards
                        });
  ASSERT_TRUE(display.status.wait_until([](const auto& v) { return has_status_after(v, 10); }, 30s))
      << advisord->output();
  advisord->signal(SIGTERM);
  ASSERT_TRUE(advisord->wait_for_exit(10s)) << advisord->output();

  const dds::StatusMessage last = display.status.items().back();
  EXPECT_GE(last.rejected.not_finite, 5u);
  EXPECT_EQ(last.rejected.out_of_range, 1u);
  EXPECT_EQ(last.rejected.time_backwards, 1u);
  EXPECT_EQ(last.rejected.callsign_changed, 1u);
  EXPECT_EQ(last.rejected.malformed, 0u);
  EXPECT_EQ(last.active_aircraft, 3);
  EXPECT_EQ(last.surrogate_aircraft, 1);

  // Every update advises exactly the three valid aircraft; the NaN one never.
  bool saw_rejected_flag = false, saw_surrogate_flag = false;
  std::set<std::uint32_t> updates;
  for (const Display::Received& r : display.advisories.items()) {
    EXPECT_NE(r.advisory.id, "NANPOS");
    updates.insert(r.advisory.update);
    if (r.advisory.id == "UNK1") {
      EXPECT_TRUE(r.advisory.flags.surrogate_type);
      EXPECT_EQ(r.advisory.performance_type, "A320");
      saw_surrogate_flag = true;
    }
    saw_rejected_flag |= r.advisory.flags.input_rejected;
  }
  EXPECT_TRUE(saw_surrogate_flag);
  EXPECT_TRUE(saw_rejected_flag);
  const auto advised = display.advised_per_update();
  // The last update may be cut short by the stop (its advisories still on the wire when
  // the display stops reading); every earlier one must be complete.
  std::uint32_t last_update = 0;
  for (const dds::StatusMessage& s : display.status.items()) last_update = std::max(last_update, s.update);
  for (const dds::StatusMessage& s : display.status.items()) {
    if (s.active_aircraft == 0 || s.update == last_update) continue;
    EXPECT_EQ(static_cast<int>(advised.at(s.update).size()), s.active_aircraft) << "update " << s.update;
  }
  const std::string log = advisord->output();
  EXPECT_NE(log.find("aircraft NANPOS: sample rejected (not_finite)"), std::string::npos) << log;
  // Logged once per aircraft and reason, though rejected every cycle.
  EXPECT_EQ(log.find("aircraft NANPOS: sample rejected"), log.rfind("aircraft NANPOS: sample rejected")) << log;
  EXPECT_NE(log.find("aircraft UNK1: type 'ZZZZ' has no performance data, advised on a surrogate"), std::string::npos);
}

TEST(ServiceRobustness, ABudgetTooSmallGivesFlaggedFallbacksNeverAMissingAdvisory) {
  const int domain = 124;
  Display display(domain);
  // 1 ms to solve and 2 ms to publish of a 500 ms interval: no solve can make it.
  auto advisord = start_advisord(domain, "tiny_budget_advisord",
                                 {"--budget-fraction", "0.001", "--publish-fraction", "0.002", "--particles", "2048"});
  ASSERT_TRUE(display.states().wait_for_readers(1, 20s)) << advisord->output();
  StraightSource source(display, {flying("A", -20000.0f, 0.0f), flying("B", 20000.0f, 5000.0f)}, kInterval);
  ASSERT_TRUE(display.status.wait_until([](const auto& v) { return has_status_after(v, 6); }, 30s))
      << advisord->output();
  advisord->signal(SIGTERM);
  ASSERT_TRUE(advisord->wait_for_exit(10s)) << advisord->output();

  const auto advised = display.advised_per_update();
  // The last update may be cut short by the stop (its advisories still on the wire when
  // the display stops reading); every earlier one must be complete.
  std::uint32_t last_update = 0;
  for (const dds::StatusMessage& s : display.status.items()) last_update = std::max(last_update, s.update);
  for (const dds::StatusMessage& s : display.status.items()) {
    if (s.active_aircraft == 0 || s.update == last_update) continue;
    EXPECT_FALSE(s.deadline_met) << "update " << s.update;
    EXPECT_EQ(s.fallback_advisories, s.active_aircraft) << "update " << s.update;
    ASSERT_EQ(static_cast<int>(advised.at(s.update).size()), s.active_aircraft) << "update " << s.update;
  }
  for (const Display::Received& r : display.advisories.items()) {
    EXPECT_TRUE(r.advisory.flags.fallback) << r.advisory.id << " update " << r.advisory.update;
    EXPECT_NE(r.advisory.plan_source, dds::PlanSource::Solved);
    EXPECT_EQ(r.advisory.trajectory.size(), 6u);
  }
}

TEST(ServiceRobustness, AfterAKillAndARestartAdvisoriesResumeWithinOneInterval) {
  const int domain = 125;
  Display display(domain);
  auto advisord = start_advisord(domain, "restart_advisord_1");
  ASSERT_TRUE(display.states().wait_for_readers(1, 20s)) << advisord->output();
  StraightSource source(display, {flying("A", -20000.0f, 0.0f), flying("B", 20000.0f, 5000.0f)}, kInterval);
  ASSERT_TRUE(display.advisories.wait_for_count(6, 20s)) << advisord->output();

  advisord->signal(SIGKILL);
  ASSERT_TRUE(advisord->wait_for_exit(5s));
  const auto killed_at = Clock::now();
  // A display sees the service die (liveliness, 1 s lease).
  ASSERT_TRUE(display.service_alive.wait_until(
      [&](const auto& v) { return !v.empty() && v.back().writers == 0 && v.back().at > killed_at; }, 5s));
  const auto noticed_at = display.service_alive.items().back().at;
  const std::size_t before = display.advisories.items().size();

  const auto restarted_at = Clock::now();
  auto again = start_advisord(domain, "restart_advisord_2");
  ASSERT_TRUE(display.service_alive.wait_until(
      [&](const auto& v) { return !v.empty() && v.back().writers > 0 && v.back().at > restarted_at; }, 20s))
      << again->output();
  const auto alive_at = display.service_alive.items().back().at;
  ASSERT_TRUE(display.advisories.wait_for_count(before + 2, 20s)) << again->output();
  const auto resumed_at = display.advisories.items()[before].at;
  const auto ms = [](auto d) { return std::chrono::duration_cast<std::chrono::milliseconds>(d).count(); };
  std::cout << "kill to liveliness lost " << ms(noticed_at - killed_at) << " ms; restart to service discovered "
            << ms(alive_at - restarted_at) << " ms; to first advisory " << ms(resumed_at - restarted_at)
            << " ms (interval " << ms(kInterval) << " ms)\n";
  EXPECT_LE(noticed_at - killed_at, 2s);
  // The states are kept for late joiners, so the restarted service has the picture as soon as
  // it is discovered, and its first update follows within an interval.
  EXPECT_LE(resumed_at - std::max(alive_at, restarted_at), kInterval) << again->output();
  again->signal(SIGTERM);
  EXPECT_TRUE(again->wait_for_exit(10s));
}

}  // namespace
}  // namespace tma::testing
