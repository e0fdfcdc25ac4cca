// FinalSelection::BestOfIterations (core/final_selection.hpp): the best particle of any
// iteration that competes, not only the last one's. Late in the report's schedule, with
// hundreds of samples behind each weight, no particle may hold every aircraft feasible; the
// best of the earlier iterations then gives a plan that holds in winds it never saw.
#include <gtest/gtest.h>

#include <cstring>

#include "adapters/config/scenario_config.hpp"
#include "adapters/config/scenario_problem.hpp"
#include "adapters/config/solver_config.hpp"
#include "core/cpu_backend.hpp"
#include "core/final_selection.hpp"
#include "core/performance.hpp"
#include "core/plan_quality.hpp"
#include "core/smc_optimiser.hpp"

namespace tma {
namespace {

/// The first ten aircraft of tma-bench's scenario with the report's model (as tma-bench
/// builds them: config::scenario_problem).
struct BenchProblem {
  SmcProblem problem;
  SmcSettings smc;
};

BenchProblem bench_problem() {
  const config::SolverConfig sv = config::load_solver_config(std::string(TMA_SOURCE_DIR) + "/config/solver/report.yaml");
  const PerformanceParams a320 = a320_performance();
  const config::ScenarioConfig sc = config::load_scenario_config(
      std::string(TMA_SOURCE_DIR) + "/config/scenarios/bench.yaml", sv.model, [](const std::string&) { return 0; },
      [&](int) -> const PerformanceParams& { return a320; });
  BenchProblem b;
  b.problem = config::scenario_problem(sc, sv.model, 10);
  b.smc = sv.smc;
  b.smc.warm_start = false;
  // Fewer particles and a schedule that reaches the report's 745 samples at J = 50: the
  // report's run in a fraction of its time.
  b.smc.particles = 64;
  b.smc.iterations = 50;
  b.smc.schedule.rate = 0.1;
  return b;
}

TEST(FinalSelection, TheBestOfTheIterationsHoldsWhereTheLastIterationsBestFails) {
  BenchProblem b = bench_problem();
  CpuBackend cpu(2);
  const SmcResult last = run_smc(cpu, b.problem, b.smc, 0, {}, {});
  b.smc.final_selection = FinalSelection::BestOfIterations;
  const SmcResult best = run_smc(cpu, b.problem, b.smc, 0, {}, {});
  ASSERT_TRUE(last.status.ok && best.status.ok);
  const PlanQuality q_last = plan_quality(b.problem, last.best.controls, 128, 7);
  const PlanQuality q_best = plan_quality(b.problem, best.best.controls, 128, 7);
  std::printf("last iteration: %d aircraft failed, feasible in %.3f of the winds, objective %.4f\n",
              last.best.failed_aircraft, q_last.feasible_fraction, q_last.mean_objective);
  std::printf("best of iterations (from iteration %d): feasible in %.3f, objective %.4f\n", best.best.iteration,
              q_best.feasible_fraction, q_best.mean_objective);
  EXPECT_GT(last.best.failed_aircraft, 0) << "the last iteration's best holds: nothing to show";
  EXPECT_TRUE(best.earlier_plan);
  EXPECT_LT(best.best.iteration, b.smc.iterations);
  EXPECT_EQ(best.best.failed_aircraft, 0);
  EXPECT_GE(q_best.feasible_fraction, 0.95);
  EXPECT_GT(q_best.aircraft_feasible_fraction, q_last.aircraft_feasible_fraction);
}

TEST(FinalSelection, AStalledRunStopsEarlyWithItsBestPlan) {
  BenchProblem b = bench_problem();
  b.smc.final_selection = FinalSelection::BestOfIterations;
  b.smc.stop_after_stalled_iterations = 4;
  CpuBackend cpu(2);
  const SmcResult r = run_smc(cpu, b.problem, b.smc, 0, {}, {});
  ASSERT_TRUE(r.status.ok);
  EXPECT_TRUE(r.stalled);
  EXPECT_FALSE(r.stopped_early) << "a stall is not the budget's end";
  EXPECT_LT(r.iterations_done, b.smc.iterations);
  // The plan is the best of the iterations run: it ranks (per sample) at least as the
  // last one run.
  CpuBackend again(2);
  SmcSettings upto = b.smc;
  upto.final_selection = FinalSelection::LastIteration;
  upto.iterations = r.iterations_done;
  const SmcResult to_stall = run_smc(again, b.problem, upto, 0, {}, {});
  ASSERT_TRUE(to_stall.status.ok);
  EXPECT_FALSE(ranks_above(per_sample_rank(to_stall.best), per_sample_rank(r.best)));
}

TEST(FinalSelection, TheReportsSelectionIsTheDefaultAndUnchanged) {
  // The default runs no extra work: the same plan, bit for bit, as asking for the last
  // iteration's best particle alone (Determinism covers the thread counts).
  BenchProblem b = bench_problem();
  b.smc.iterations = 8;
  EXPECT_EQ(SmcSettings{}.final_selection, FinalSelection::LastIteration);
  CpuBackend a(2), c(2);
  const SmcResult r = run_smc(a, b.problem, b.smc, 0, {}, {});
  ASSERT_TRUE(c.load(b.problem, b.smc, 0, {}, {}).ok);
  for (int j = 1; j <= b.smc.iterations; ++j) {
    ASSERT_TRUE(c.evaluate(j, b.smc.schedule.samples(j)).ok);
    if (j < b.smc.iterations) {
      ASSERT_TRUE(c.resample_and_perturb(j).ok);
    }
  }
  BestParticle direct;
  ASSERT_TRUE(c.best(direct).ok);
  EXPECT_FALSE(r.earlier_plan);
  ASSERT_EQ(r.best.controls.size(), direct.controls.size());
  EXPECT_EQ(0, std::memcmp(r.best.controls.data(), direct.controls.data(), direct.controls.size() * sizeof(Control)));
}

}  // namespace
}  // namespace tma
