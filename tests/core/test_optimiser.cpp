// The SMC optimiser finds the known optimum of a small synthetic problem, and zero-weight
// particles never survive resampling.
#include <gtest/gtest.h>

#include <cmath>

#include "core/cpu_backend.hpp"
#include "core/performance.hpp"
#include "core/rollout.hpp"
#include "core/smc_optimiser.hpp"
#include "test_problems.hpp"

namespace tma {
namespace {

/// One departure, calm air, whose only objective is the altitude term: the optimum is to
/// climb at gamma_max at every step (the higher, the closer to a far target).
SmcProblem climb_problem() {
  SmcProblem p = calm_departure_problem();
  p.model.departure_weights = DepartureWeights{0.0f, 0.0f, 1.0f, 0.0f};
  return p;
}

double score_of(const SmcProblem& p, const std::vector<Control>& controls) {
  RolloutAircraft out[1];
  rollout_sample(p.view(), controls.data(), nullptr, out);
  return out[0].violations == 0 ? out[0].total : -1.0;
}

TEST(SmcOptimiser, FindsTheKnownOptimumOfAClimb) {
  const SmcProblem p = climb_problem();
  const int h = p.model.horizon;
  std::vector<Control> optimum(static_cast<std::size_t>(h), Control{1.0f, 0.0f, p.model.envelope.climb_max_rad});
  const double best_possible = score_of(p, optimum);
  ASSERT_GT(best_possible, 0.0);

  SmcSettings s;
  s.particles = 512;
  s.iterations = 60;
  s.threads = 2;
  CpuBackend backend(2);
  const SmcResult r = run_smc(backend, p, s, 0, {}, {});
  ASSERT_TRUE(r.status.ok) << r.status.reason;
  EXPECT_EQ(r.iterations_done, 60);
  EXPECT_EQ(r.best.failed_aircraft, 0);
  const double found = score_of(p, r.best.controls);
  // The weights are products of costs (no tempering), so the pull towards the optimum
  // weakens as it nears it: within 1 % of the optimal score, and the early climb at the
  // limit. The last steps matter least (they move one predicted point each).
  EXPECT_GT(found, 0.99 * best_possible) << "found " << found << " of " << best_possible;
  EXPECT_LE(found, best_possible + 1e-6);
  for (int k = 0; k < h - 2; ++k) {
    EXPECT_GT(r.best.controls[static_cast<std::size_t>(k)].climb_rad, p.model.envelope.climb_max_rad - 1.0f * kDegToRad)
        << "step " << k;
  }
}

TEST(SmcOptimiser, AnytimeStopReturnsTheLastCompletedIteration) {
  const SmcProblem p = climb_problem();
  SmcSettings s;
  s.particles = 256;
  s.iterations = 100;
  CpuBackend backend(1);
  const SmcResult r = run_smc(backend, p, s, 0, {}, {}, std::chrono::steady_clock::now());
  ASSERT_TRUE(r.status.ok);
  EXPECT_TRUE(r.stopped_early);
  EXPECT_EQ(r.iterations_done, 1);
  EXPECT_EQ(r.best.iteration, 1);
  EXPECT_EQ(r.best.controls.size(), static_cast<std::size_t>(p.model.horizon));
}

TEST(SmcOptimiser, InfeasibleParticlesAreNeverResampled) {
  // Altitude floor above the start: every particle that does not climb fast enough fails.
  SmcProblem p = climb_problem();
  p.model.envelope.z_min_m = 2150;  // must gain 150 m in the first step (max is about 260 m)
  SmcSettings s;
  s.particles = 400;
  s.iterations = 2;
  s.perturbation = PerturbationSigma{0.0f, 0.0f, 0.0f};
  CpuBackend backend(2);
  ASSERT_TRUE(backend.load(p, s, 0, {}, {}).ok);
  ASSERT_TRUE(backend.evaluate(1, 3).ok);
  std::vector<bool> feasible(static_cast<std::size_t>(s.particles));
  int n_feasible = 0;
  for (int l = 0; l < s.particles; ++l) {
    feasible[static_cast<std::size_t>(l)] = std::isfinite(backend.log_weights()[static_cast<std::size_t>(l)]);
    n_feasible += feasible[static_cast<std::size_t>(l)];
  }
  ASSERT_GT(n_feasible, 0);
  ASSERT_LT(n_feasible, s.particles);
  const std::vector<Control> before = backend.controls();
  ASSERT_TRUE(backend.resample_and_perturb(1).ok);
  const int h = p.model.horizon;
  for (int l = 0; l < s.particles; ++l) {
    // With zero perturbation, each new particle is an exact copy of a feasible ancestor.
    bool from_feasible = false;
    for (int a = 0; a < s.particles && !from_feasible; ++a) {
      if (!feasible[static_cast<std::size_t>(a)]) continue;
      bool same = true;
      for (int k = 0; k < h; ++k) {
        const Control& x = backend.controls()[static_cast<std::size_t>(l * h + k)];
        const Control& y = before[static_cast<std::size_t>(a * h + k)];
        same = same && x.throttle == y.throttle && x.bank_rad == y.bank_rad && x.climb_rad == y.climb_rad;
      }
      from_feasible = same;
    }
    ASSERT_TRUE(from_feasible) << "particle " << l;
  }
}

}  // namespace
}  // namespace tma
