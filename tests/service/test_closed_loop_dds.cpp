// The full loop across processes (tma-advisord + tma-plant over Fast DDS on loopback, own
// domain ids 121-122): in lockstep it reproduces tma-sim bit for bit; in real time, on an
// accelerated clock, every active aircraft gets an advisory every interval and the traffic
// lands and leaves with no separation loss.
#include <gtest/gtest.h>

#include <csignal>
#include <regex>

#include "core/trajectory_digest.hpp"
#include "harness.hpp"
#include "sim_run.hpp"

namespace tma::testing {
namespace {

using namespace std::chrono_literals;

const std::string kScenario = source_path("config/service/test/short_mixed.yaml");
const std::string kSolver = source_path("config/service/test/solver.yaml");

/// The hex digest tma-plant prints after its summary.
std::string printed_digest(const std::string& output) {
  std::smatch m;
  return std::regex_search(output, m, std::regex("trajectory digest ([0-9a-f]{16})")) ? m[1].str() : std::string();
}

TEST(ClosedLoopDds, LockstepReproducesTmaSimBitForBit) {
  const int domain = 121;
  auto advisord = start_advisord(domain, "lockstep_advisord", {"--lockstep", "--quiet"});
  auto plant = start_plant(domain, kScenario, "lockstep_plant", {"--lockstep", "--quiet"});
  const std::optional<int> plant_rc = plant->wait_for_exit(120s);
  ASSERT_TRUE(plant_rc) << "tma-plant did not finish\n" << plant->output();
  EXPECT_EQ(*plant_rc, 0) << plant->output();
  advisord->signal(SIGTERM);
  const std::optional<int> adv_rc = advisord->wait_for_exit(10s);
  ASSERT_TRUE(adv_rc) << "tma-advisord did not stop on SIGTERM\n" << advisord->output();
  EXPECT_EQ(*adv_rc, 0) << advisord->output();

  // The same scenario, profile and seeds in one process.
  sim::SimOptions o;
  o.scenario_path = kScenario;
  o.solver_path = kSolver;
  o.threads = 2;
  o.write_files = false;
  const SimResult sim = sim::simulate(o, nullptr);
  char expected[17];
  std::snprintf(expected, sizeof expected, "%016llx", static_cast<unsigned long long>(trajectory_digest(sim.trajectory)));
  EXPECT_EQ(printed_digest(plant->output()), std::string(expected)) << plant->output();
  EXPECT_EQ(sim.landed, 2);
  EXPECT_EQ(sim.exited, 2);
  EXPECT_NE(plant->output().find("total: 2 landed, 2 exited, 0 failed"), std::string::npos) << plant->output();
}

TEST(ClosedLoopDds, RealTimeLoopAdvisesEveryActiveAircraftEveryInterval) {
  const int domain = 122;
  Display display(domain);
  auto advisord = start_advisord(domain, "realtime_advisord");
  auto plant = start_plant(domain, kScenario, "realtime_plant", {"--rate", "20"});
  const std::optional<int> plant_rc = plant->wait_for_exit(120s);
  ASSERT_TRUE(plant_rc) << "tma-plant did not finish\n" << plant->output();
  // All landed or left, no separation loss (tma-plant's exit code, as tma-sim's).
  EXPECT_EQ(*plant_rc, 0) << plant->output();
  advisord->signal(SIGINT);
  const std::optional<int> adv_rc = advisord->wait_for_exit(10s);
  ASSERT_TRUE(adv_rc) << "tma-advisord did not stop on SIGINT\n" << advisord->output();
  EXPECT_EQ(*adv_rc, 0) << advisord->output();

  const std::vector<dds::StatusMessage> statuses = display.status.items();
  const auto advised = display.advised_per_update();
  int updates_with_traffic = 0;
  for (const dds::StatusMessage& s : statuses) {
    EXPECT_EQ(s.advisories, s.active_aircraft) << "update " << s.update;
    if (s.active_aircraft == 0) continue;
    ++updates_with_traffic;
    const auto it = advised.find(s.update);
    ASSERT_NE(it, advised.end()) << "no advisory at all in update " << s.update;
    EXPECT_EQ(static_cast<int>(it->second.size()), s.active_aircraft) << "update " << s.update;
  }
  EXPECT_GE(updates_with_traffic, 30) << plant->output();
  // A newly entered aircraft may miss the update it entered in when the machine is loaded;
  // none may go unadvised for longer.
  std::smatch m;
  const std::string out = plant->output();
  ASSERT_TRUE(std::regex_search(out, m, std::regex("(\\d+) aircraft-steps flown without an advisory"))) << out;
  EXPECT_LE(std::stoi(m[1].str()), 4) << out;
}

}  // namespace
}  // namespace tma::testing
