// The full loop across processes (tma-advisord + tma-plant over Fast DDS on loopback, own
// domain ids 121, 122, 126, 127, 128): in lockstep it reproduces tma-sim bit for bit, goes on
// after the service is killed and restarted, and answers the next run of a source that was
// killed; in real time, on an accelerated clock, every active aircraft gets an advisory
// every interval and the traffic lands and leaves with no separation loss.
#include <gtest/gtest.h>

#include <csignal>
#include <regex>
#include <thread>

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

/// Waits (at most 60 s) until a lockstep tma-plant has printed the line of step `step`, then
/// kills `victim` (the plant itself or the service) with SIGKILL and waits for it to go;
/// false if the step never came or the victim did not go.
bool kill_at_step(ChildProcess& plant, ChildProcess& victim, int step) {
  char line[16];
  std::snprintf(line, sizeof line, "step %4d ", step);
  const auto until = std::chrono::steady_clock::now() + 60s;
  while (plant.output().find(line) == std::string::npos && std::chrono::steady_clock::now() < until) {
    std::this_thread::sleep_for(1ms);
  }
  const bool reached = plant.output().find(line) != std::string::npos;
  victim.signal(SIGKILL);
  return victim.wait_for_exit(5s).has_value() && reached;
}

/// tma-sim's run of `scenario` with `solver` in this process, and its trajectory digest.
SimResult simulate_in_process(const std::string& scenario, const std::string& solver, std::string* digest) {
  sim::SimOptions o;
  o.scenario_path = scenario;
  o.solver_path = solver;
  o.solver.threads = 2;
  o.write_files = false;
  SimResult result = sim::simulate(o, nullptr);
  *digest = trajectory_digest_hex(result.trajectory);
  return result;
}

/// Runs tma-advisord and tma-plant in lockstep on `scenario` with `solver` for both, and the
/// same in one process (tma-sim's simulate); returns the digests and the plant's output.
struct LockstepRun {
  std::string dds_digest;
  std::string sim_digest;
  std::string plant_output;
  std::vector<std::string> later_dds_digests;  ///< of the runs after the first, in turn
  SimResult sim;
};

/// `service` must predict with the scenario's wind model (the service reads it from its own
/// config, tma-sim from the scenario). `plant_runs`: tma-plant runs the scenario that many
/// times in turn against the one service.
LockstepRun run_lockstep(int domain, const std::string& scenario, const std::string& solver,
                         std::chrono::seconds limit,
                         const std::string& service = source_path("config/service/test/advisord.yaml"),
                         int plant_runs = 1) {
  LockstepRun r;
  auto advisord =
      start_advisord(domain, "lockstep_advisord", {"--lockstep", "--quiet", "--solver", solver}, service);
  for (int run = 0; run < plant_runs; ++run) {
    // A step that gets no answer ends the plant's run with an error well before `limit`.
    auto plant = start_plant(domain, scenario, "lockstep_plant_" + std::to_string(run),
                             {"--lockstep", "--quiet", "--solver", solver, "--step-timeout", "30"});
    const std::optional<int> plant_rc = plant->wait_for_exit(limit);
    const std::string output = plant->output();
    EXPECT_TRUE(plant_rc) << "tma-plant did not finish (run " << run + 1 << ")\n" << output;
    EXPECT_EQ(output.find("did not all arrive"), std::string::npos)
        << "run " << run + 1 << "\n" << output << "\n--- tma-advisord ---\n" << advisord->output();
    if (run == 0) {
      r.plant_output = output;
      r.dds_digest = printed_digest(output);
    } else {
      r.later_dds_digests.push_back(printed_digest(output));
    }
  }
  advisord->signal(SIGTERM);
  const std::optional<int> adv_rc = advisord->wait_for_exit(10s);
  EXPECT_TRUE(adv_rc) << "tma-advisord did not stop on SIGTERM\n" << advisord->output();
  if (adv_rc) {
    EXPECT_EQ(*adv_rc, 0) << advisord->output();
  }

  r.sim = simulate_in_process(scenario, solver, &r.sim_digest);
  return r;
}

// The acceptance on the whole mixed scenario, with the Quick start's service config
// (the correlated wind, as the scenario): about 3 minutes on 2 cores (two runs of about 240
// updates), so not in the default suite; run it with
// --gtest_also_run_disabled_tests --gtest_filter='*WholeMixed*'.
TEST(ClosedLoopDds, DISABLED_LockstepReproducesTmaSimOnTheWholeMixedScenario) {
  const LockstepRun r = run_lockstep(126, source_path("config/scenarios/mixed.yaml"),
                                     source_path("config/solver/test.yaml"), 1800s,
                                     source_path("config/service/advisord.yaml"));
  EXPECT_EQ(r.dds_digest, r.sim_digest) << r.plant_output;
  EXPECT_EQ(r.sim.landed, 10);
  EXPECT_EQ(r.sim.exited, 10);
  EXPECT_EQ(r.sim.separation_losses, 0);
}

// Run three times in turn against one service: each run is a new one for the service (its
// frames count from 0 again, its aircraft come back with the same ids and earlier times), and
// each reproduces tma-sim.
TEST(ClosedLoopDds, LockstepReproducesTmaSimBitForBitRunAfterRun) {
  const LockstepRun r = run_lockstep(121, kScenario, kSolver, 120s,
                                     source_path("config/service/test/advisord.yaml"), 3);
  EXPECT_EQ(r.dds_digest, r.sim_digest) << r.plant_output;
  EXPECT_EQ(r.later_dds_digests, std::vector<std::string>(2, r.sim_digest));
  EXPECT_EQ(r.sim.landed, 2);
  EXPECT_EQ(r.sim.exited, 2);
  EXPECT_NE(r.plant_output.find("total: 2 landed, 2 exited, 0 failed"), std::string::npos) << r.plant_output;
}

// The frame a lockstep source waits on is kept for late joiners, so a service killed mid-run
// and started again answers it, and the run goes on to the end instead of stopping at that
// step (the plan book starts empty, so the traffic flies differently from tma-sim: not bit
// for bit).
TEST(ClosedLoopDds, LockstepRunGoesOnAfterTheServiceIsKilledAndRestarted) {
  const int domain = 127;
  const std::vector<std::string> service_args{"--lockstep", "--solver", kSolver};
  auto first = start_advisord(domain, "lockstep_restart_advisord_1", service_args);
  auto plant = start_plant(domain, kScenario, "lockstep_restart_plant",
                           {"--lockstep", "--solver", kSolver, "--step-timeout", "30"});
  ASSERT_TRUE(kill_at_step(*plant, *first, 5)) << plant->output();
  ASSERT_FALSE(plant->wait_for_exit(0ms)) << "the run ended before the service was killed\n" << plant->output();
  auto again = start_advisord(domain, "lockstep_restart_advisord_2", service_args);
  const std::optional<int> plant_rc = plant->wait_for_exit(120s);
  ASSERT_TRUE(plant_rc) << "tma-plant did not finish\n" << plant->output();
  again->signal(SIGTERM);
  EXPECT_TRUE(again->wait_for_exit(10s));
  const std::string out = plant->output();
  EXPECT_EQ(*plant_rc, 0) << out << "\n--- restarted tma-advisord ---\n" << again->output();
  EXPECT_EQ(out.find("did not all arrive"), std::string::npos) << out;
  EXPECT_NE(out.find("total: 2 landed, 2 exited, 0 failed"), std::string::npos) << out;
  // The restarted service's first update is the frame the plant was waiting on, not 0.
  std::smatch m;
  const std::string service_out = again->output();
  ASSERT_TRUE(std::regex_search(service_out, m, std::regex("update +([0-9]+) +active"))) << service_out;
  EXPECT_GE(std::stoi(m[1].str()), 5) << service_out;
}

// A lockstep source killed before it disposed of its aircraft (SIGKILL) leaves them in the
// service's picture, ahead in time, and its next run's samples are rejected against them
// (going back in time, or stale). The next run's first frame drops them and admits those
// samples, so the run goes through, bit for bit with tma-sim, instead of stopping at step 0.
TEST(ClosedLoopDds, LockstepRunAfterTheSourceWasKilledReproducesTmaSim) {
  const int domain = 128;
  auto advisord = start_advisord(domain, "lockstep_killed_source_advisord", {"--lockstep", "--solver", kSolver});
  auto killed = start_plant(domain, kScenario, "lockstep_killed_source_plant_1",
                            {"--lockstep", "--solver", kSolver, "--step-timeout", "30"});
  ASSERT_TRUE(kill_at_step(*killed, *killed, 5)) << killed->output();
  auto plant = start_plant(domain, kScenario, "lockstep_killed_source_plant_2",
                           {"--lockstep", "--quiet", "--solver", kSolver, "--step-timeout", "30"});
  const std::optional<int> plant_rc = plant->wait_for_exit(120s);
  advisord->signal(SIGTERM);
  EXPECT_TRUE(advisord->wait_for_exit(10s));
  const std::string out = plant->output(), service_out = advisord->output();
  ASSERT_TRUE(plant_rc) << "tma-plant did not finish\n" << out << "\n--- tma-advisord ---\n" << service_out;
  EXPECT_EQ(*plant_rc, 0) << out << "\n--- tma-advisord ---\n" << service_out;
  EXPECT_NE(service_out.find("aircraft of the last run left the picture"), std::string::npos) << service_out;
  std::string sim_digest;
  const SimResult sim = simulate_in_process(kScenario, kSolver, &sim_digest);
  EXPECT_EQ(printed_digest(out), sim_digest) << out;
  EXPECT_EQ(sim.landed, 2);
  EXPECT_NE(out.find("total: 2 landed, 2 exited, 0 failed"), std::string::npos) << out;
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
