// What the optimiser does when a constraint cannot hold: the aircraft that left its envelope
// stops being integrated in that rollout, and when no plan is feasible the chosen one keeps
// every aircraft it can inside its envelope, then holds longest (smc_kernels.hpp
// resampling_log_weight, particle_rank).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "core/cpu_backend.hpp"
#include "core/performance.hpp"
#include "core/philox.hpp"
#include "core/rollout.hpp"
#include "core/smc_kernels.hpp"
#include "core/smc_optimiser.hpp"
#include "test_problems.hpp"

namespace tma {
namespace {

/// Steps the plan holds in the nominal rollout (H when it is feasible throughout).
int steps_held(const SmcProblem& p, const std::vector<Control>& plan) {
  std::vector<RolloutAircraft> out(static_cast<std::size_t>(p.n_aircraft()));
  rollout_sample(p.view(), plan.data(), nullptr, out.data());
  return out[0].feasible_steps;
}

TEST(Rollout, AnAircraftThatStallsIsNotIntegratedPastItsEnvelope) {
  // Idle thrust in the steepest climb for five minutes: the speed falls through v_min
  // within a few steps. Integrating on used to run the TAS through zero and on to -1e15.
  const int h = 30;
  const SmcProblem p = calm_departure_problem(h);
  const std::vector<Control> stall(static_cast<std::size_t>(h), Control{0.0f, 0.0f, p.model.envelope.climb_max_rad});
  std::vector<AircraftState> trajectory(static_cast<std::size_t>(h));
  std::vector<RolloutAircraft> out(static_cast<std::size_t>(p.n_aircraft()));
  RolloutRecord record;
  record.trajectory = trajectory.data();
  rollout_sample(p.view(), stall.data(), nullptr, out.data(), record);
  ASSERT_NE(out[0].violations & kViolSpeed, 0u);
  const int held = out[0].feasible_steps;
  ASSERT_GT(held, 0);
  ASSERT_LT(held, h / 2);
  const AircraftState& last = trajectory[static_cast<std::size_t>(held)];  // the first state outside
  EXPECT_LT(last.tas_mps, p.model.envelope.tas_min_mps);
  EXPECT_GT(last.tas_mps, 0.0f);
  for (int k = held; k < h; ++k) {
    const AircraftState& s = trajectory[static_cast<std::size_t>(k)];
    EXPECT_EQ(s.tas_mps, last.tas_mps) << "step " << k;
    EXPECT_EQ(s.z_m, last.z_m) << "step " << k;
    EXPECT_TRUE(std::isfinite(s.x_m) && std::isfinite(s.y_m)) << "step " << k;
  }
}

TEST(Rollout, ASeparationLossIsCountedFromTheStepItHappens) {
  // Two departures side by side, 1 NM apart at the same height: lost from the first step.
  SmcProblem p = calm_departure_problem(6);
  AircraftTask second = p.tasks[0];
  second.initial.y_m += 1852.0f;
  p.tasks.push_back(second);
  prepare_tasks(p);
  const std::vector<Control> level(12, Control{0.5f, 0.0f, 0.0f});
  std::vector<RolloutAircraft> out(static_cast<std::size_t>(p.n_aircraft()));
  rollout_sample(p.view(), level.data(), nullptr, out.data());
  for (const RolloutAircraft& o : out) {
    EXPECT_EQ(o.violations, kViolSeparation);
    EXPECT_EQ(o.feasible_steps, 0);
  }
}

TEST(Rollout, AnUnavoidableLossRecordsHowCloseTheAircraftCame) {
  // Two departures 2 km apart at one height: separation is lost after the first step
  // whatever they do. Flying apart (150 m/s each, 5 km after the first step) they came no
  // closer than 5 km; on parallel tracks they stay 2 km apart. The first failure is at step
  // 0 in both, so only the closest approach tells the plan that ends the conflict.
  const int h = 6;
  SmcProblem p = calm_departure_problem(h);
  p.tasks[0].initial.chi_rad = -0.5f * kPi;  // south
  AircraftTask second = p.tasks[0];
  second.initial.y_m += 2000.0f;
  second.initial.chi_rad = 0.5f * kPi;  // north
  p.tasks.push_back(second);
  prepare_tasks(p);
  const SeparationMinima planning = planning_minima(p.model.separation);
  const std::vector<Control> level(2 * h, Control{0.5f, 0.0f, 0.0f});
  std::vector<RolloutAircraft> apart(2), parallel(2);
  rollout_sample(p.view(), level.data(), nullptr, apart.data());
  p.tasks[1].initial.chi_rad = p.tasks[0].initial.chi_rad;
  prepare_tasks(p);
  rollout_sample(p.view(), level.data(), nullptr, parallel.data());
  for (int i = 0; i < 2; ++i) {
    EXPECT_EQ(apart[i].violations, kViolSeparation);
    EXPECT_EQ(apart[i].feasible_steps, 0);
    EXPECT_EQ(parallel[i].feasible_steps, 0);
    EXPECT_NEAR(apart[i].closest_level, kSeparationLevels * 5000.0f / planning.horizontal_m, 1.5f);
    EXPECT_NEAR(parallel[i].closest_level, kSeparationLevels * 2000.0f / planning.horizontal_m, 1.5f);
    EXPECT_GT(sample_survival(apart[i]), sample_survival(parallel[i]));
  }
}

TEST(Separation, TheLevelOfALossIsTheLargerShareOfTheMinima) {
  const SeparationMinima m{5556.0f, 304.8f, 0.0f};
  AircraftState a, b;
  a.z_m = b.z_m = 1000.0f;
  b.x_m = 0.5f * m.horizontal_m;
  EXPECT_EQ(separation_level(m, a, b), kSeparationLevels / 2);
  b.z_m += 0.76f * m.vertical_m;  // vertically the larger share: floor(64 x 0.76)
  EXPECT_EQ(separation_level(m, a, b), 3 * kSeparationLevels / 4);
  EXPECT_EQ(separation_level(m, a, a), 0);
  b.x_m = 0.9999f * m.horizontal_m;
  b.z_m = a.z_m;
  EXPECT_EQ(separation_level(m, a, b), kSeparationLevels - 1);
  b.x_m = NAN;
  EXPECT_EQ(separation_level(m, a, b), 0);  // as close as it gets
}

TEST(Survival, StepsHeldAndEnvelopeFailuresAreToldApartExactly) {
  // The extremes: 65,535 samples of the most survival steps a 32-step horizon gives, every
  // one of them out of the envelope.
  for (int steps : {0, 1, 17, 65535 * ((kSeparationLevels + 1) * 32 + kSeparationLevels)}) {
    for (int failures : {0, 1, 3, 65535}) {
      const double v = survival_of(steps, failures);
      EXPECT_EQ(survival_steps_held(v), static_cast<double>(steps)) << steps << " " << failures;
      EXPECT_EQ(survival_envelope_failures(v), static_cast<double>(failures)) << steps << " " << failures;
    }
  }
  // Summed per sample as the CPU does, or as two counts as the GPU does: the same value.
  EXPECT_EQ(survival_of(4, 0) + survival_of(0, 1) + survival_of(6, 0), survival_of(10, 1));
}

TEST(ParticleRank, AnAircraftOutOfItsEnvelopeRanksBelowTwoLossesOfSeparation) {
  // Two aircraft in conflict, 8 samples of 6 steps. Particle A dives the first out of its
  // envelope at step 3 in every sample, which leaves the second feasible (a rollout stops
  // checking an aircraft out of its envelope); in particle B both lose separation for two
  // steps and hold the other four. A ranked first (fewest failed aircraft) and flew the
  // arrival of the mixed scenario's seed 7 into the ground; B must.
  const double a[2] = {-INFINITY, -3.0}, b[2] = {-INFINITY, -INFINITY};
  const double a_survival[2] = {8 * survival_of(3, 1), 8.0 * 6}, b_survival[2] = {8.0 * 4, 8.0 * 4};
  const ParticleRank ra = particle_rank(a, a_survival, 2), rb = particle_rank(b, b_survival, 2);
  EXPECT_EQ(ra.left_envelope, 1);
  EXPECT_EQ(rb.left_envelope, 0);
  EXPECT_TRUE(ranks_above(rb, ra));
  EXPECT_FALSE(ranks_above(ra, rb));
  EXPECT_TRUE(ranks_above(ra, worst_rank()));
  // Resampling when no particle is feasible: a sample out of the envelope weighs less than
  // any that held none of its steps inside it.
  const int h = 6, samples = 8;
  EXPECT_LT(resampling_log_weight(-INFINITY, 8 * survival_of(h, 1), samples, false, 2.0, h),
            resampling_log_weight(-INFINITY, 0.0, samples, false, 2.0, h));
  EXPECT_GT(resampling_log_weight(-INFINITY, 8.0 * 5, samples, false, 2.0, h),
            resampling_log_weight(-INFINITY, 8.0 * 4, samples, false, 2.0, h));
}

TEST(Survival, ALossLaterRanksAboveADeeperOrAShallowerOneAtTheNextStep) {
  // In a receding horizon a loss at the next step is flown; one five steps ahead may still
  // be resolved by later updates. So the steps before the first failure come first, and
  // the closest approach only tells apart plans whose first failure is as early.
  const int h = 6;
  RolloutAircraft now = fresh_rollout_aircraft(h), later = fresh_rollout_aircraft(h), deeper = fresh_rollout_aircraft(h);
  note_separation_loss(now, 0, 50);
  note_separation_loss(later, 4, 10);
  note_separation_loss(later, 5, 5);
  note_separation_loss(deeper, 0, 50);
  note_separation_loss(deeper, 1, 20);
  EXPECT_EQ(later.closest_level, 5);
  EXPECT_EQ(deeper.closest_level, 20);
  EXPECT_GT(sample_survival(later), sample_survival(now));
  EXPECT_GT(sample_survival(now), sample_survival(deeper));
  note_violations(later, kViolSpeed, 5);  // and out of the envelope at step 5
  EXPECT_LT(sample_survival(later), sample_survival(deeper));
}

TEST(SmcOptimiser, WithNoFeasiblePlanTheChosenOneHoldsLongest) {
  // 3 kg of fuel above the operating empty mass: every plan runs dry within the horizon,
  // the least thirsty last. Zero weights everywhere gave resampling nothing to select by
  // and the chosen plan was any particle's (in closed loop: an arrival stalled into the
  // ground); now the population is pulled towards the plans that hold longest.
  const int h = 6;
  SmcProblem p = calm_departure_problem(h);
  p.tasks[0].initial.mass_kg = p.perf[0].oew_kg + 3.0f;
  prepare_tasks(p);
  const std::vector<Control> frugal(static_cast<std::size_t>(h), Control{0.0f, 0.0f, -2.0f * kDegToRad});
  const int frugal_held = steps_held(p, frugal);
  ASSERT_LT(frugal_held, h) << "the test needs a problem with no feasible plan";
  ASSERT_GT(frugal_held, 0);

  // What a plan drawn uniformly holds (the old fallback).
  std::vector<int> uniform_held;
  for (std::uint32_t l = 0; l < 200; ++l) {
    RngStream rng(7, RngPurpose::InitialControls, 0, 0, l, 0);
    std::vector<Control> plan(static_cast<std::size_t>(h));
    for (Control& c : plan) c = uniform_control(p.model.envelope, rng);
    uniform_held.push_back(steps_held(p, plan));
  }
  std::sort(uniform_held.begin(), uniform_held.end());
  ASSERT_LT(uniform_held[100], frugal_held);

  SmcSettings s;
  s.particles = 256;
  s.iterations = 20;
  s.warm_start = false;
  CpuBackend backend(2);
  const SmcResult r = run_smc(backend, p, s, 0, {}, {});
  ASSERT_TRUE(r.status.ok) << r.status.reason;
  EXPECT_EQ(r.best.failed_aircraft, 1);
  EXPECT_GE(steps_held(p, r.best.controls), frugal_held);
}

}  // namespace
}  // namespace tma
