// Pair culling (issue 21 item 3, core/separation_culling.hpp): the pairs of an update that
// cannot come within the planning minima inside the horizon are not checked, and nothing
// else changes: no sample of a culled pair comes that close, and plans and weights are bit
// for bit those of checking every pair.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <random>
#include <vector>

#include "core/cpu_backend.hpp"
#include "core/flight_envelope.hpp"
#include "core/performance.hpp"
#include "core/philox.hpp"
#include "core/rollout.hpp"
#include "core/separation.hpp"
#include "core/separation_culling.hpp"
#include "core/smc_kernels.hpp"
#include "core/smc_optimiser.hpp"

namespace tma {
namespace {

AircraftTask departure_at(real x_m, real y_m, real z_m, real heading_rad) {
  AircraftTask t;
  t.role = Role::Departure;
  t.initial.x_m = x_m, t.initial.y_m = y_m, t.initial.z_m = z_m;
  t.initial.tas_mps = 120, t.initial.chi_rad = heading_rad, t.initial.mass_kg = 65000;
  t.desired_bearing_rad = heading_rad;
  t.target_alt_m = 6000;
  return t;
}

SmcProblem calm_problem(std::vector<AircraftTask> tasks) {
  SmcProblem p;
  p.perf = {a320_performance()};
  p.arrival_runway = make_runway_frame(1500, 0, kPi);
  p.tasks = std::move(tasks);
  prepare_tasks(p);
  return p;
}

bool pair_kept(const SmcProblem& p, int i, int j) {
  const ProblemView v = p.view();
  EXPECT_EQ(checks_pair(v, i, j), checks_pair(v, j, i)) << "the culling is symmetric";
  return checks_pair(v, i, j);
}

/// The horizontal distance beyond which two aircraft of these reaches are culled, as
/// may_lose_separation computes it without its rounding slack.
double horizontal_limit_m(const SmcProblem& p, int i, int j) {
  const ProblemView v = p.view();
  const double w = wind_speed_bound_mps(v.wind, v.model.horizon);
  return separation_reach_of(v, i, w).horizontal_m + separation_reach_of(v, j, w).horizontal_m +
         planning_minima(v.model.separation).horizontal_m;
}

TEST(SeparationCulling, APairIsCulledJustBeyondWhatItsSpeedsAndTheWindCanClose) {
  SmcProblem p = calm_problem({departure_at(0, 0, 2000, 0), departure_at(8000, 0, 2000, 0)});
  const double limit = horizontal_limit_m(p, 0, 1);
  // 60 s at up to 180 m/s each (they may climb past 10,000 ft's 250 kt) plus 3 NM.
  EXPECT_NEAR(limit, 2 * 60 * 180.05 + 5556, 5.0);
  EXPECT_TRUE(pair_kept(p, 0, 1));
  for (double beyond : {-200.0, 200.0}) {
    p.tasks[1].initial.x_m = static_cast<real>(limit + beyond);
    prepare_tasks(p);
    EXPECT_EQ(pair_kept(p, 0, 1), beyond < 0) << "at " << beyond << " m from the limit";
  }
  // A wind can carry both towards each other: 20 m/s of forecast moves the limit out by
  // 2 x 60 s x 20 m/s.
  WindSettings w;
  w.kind = WindKind::None;
  w.nominal.u_mps = 20;
  p.wind = WindField(w, p.model);
  p.tasks[1].initial.x_m = static_cast<real>(limit + 200.0);
  prepare_tasks(p);
  EXPECT_TRUE(pair_kept(p, 0, 1));
  EXPECT_NEAR(horizontal_limit_m(p, 0, 1) - limit, 2 * 60 * 20, 5.0);
  // Off: every pair is checked, however far apart.
  p.model.separation.cull_distant_pairs = false;
  p.tasks[1].initial.x_m = 200000;
  prepare_tasks(p);
  EXPECT_TRUE(pair_kept(p, 0, 1));
}

TEST(SeparationCulling, ALayeredPairIsCulledOnlyWhenClimbAndDescentCannotCloseTheGap) {
  // One above the other: in 60 s at 10 deg and 180 m/s one climbs 1,876 m, the other
  // descends at 6 deg 1,129 m, so 1,000 ft apart needs more than 3,310 m of height now.
  SmcProblem p = calm_problem({departure_at(0, 0, 2000, 0), departure_at(0, 0, 2000 + 3250, 0)});
  EXPECT_TRUE(pair_kept(p, 0, 1));
  p.tasks[1].initial.z_m = 2000 + 3400;
  prepare_tasks(p);
  EXPECT_FALSE(pair_kept(p, 0, 1));
  // An arrival may not climb (its phase's limit, 0 deg here): the gap it needs is smaller.
  p.model.envelope.arrival_climb_max_rad = 0;
  p.tasks[0].role = Role::Arrival;
  p.tasks[1].initial.z_m = 2000 + 2300;
  prepare_tasks(p);
  EXPECT_FALSE(pair_kept(p, 0, 1)) << "the lower one cannot climb towards the upper one";
}

/// A busy problem in a strong, quickly changing wind: a ring of arrivals, departures
/// inside it, and two aircraft close together, so that some pairs are culled and others
/// lose separation.
SmcProblem busy_problem() {
  SmcProblem p;
  p.perf = {a320_performance()};
  p.arrival_runway = make_runway_frame(1500, 0, kPi);
  p.model.tma_radius_m = 50000;
  WindSettings w;
  w.kind = WindKind::Correlated;
  w.correlation.sigma_by_altitude = {{0.0f, 6.0f}, {10000.0f, 9.0f}};
  w.correlation.beta_per_m = 1e-4f;
  w.correlation.time_scale_s = 30;
  w.grid.nx = w.grid.ny = 3;
  w.nominal.u_mps = 12, w.nominal.v_mps = -5;
  p.wind = WindField(w, p.model);
  for (int k = 0; k < 12; ++k) {
    const real b = static_cast<real>(k) * kTwoPi / 12.0f;
    AircraftTask t;
    t.initial.x_m = 45000.0f * std::cos(b), t.initial.y_m = 45000.0f * std::sin(b);
    t.initial.z_m = 2500.0f + 100.0f * static_cast<real>(k % 3), t.initial.tas_mps = 125;
    t.initial.chi_rad = b + kPi, t.initial.mass_kg = 60000;
    p.tasks.push_back(t);
  }
  for (int k = 0; k < 4; ++k) {
    const real b = 0.4f + static_cast<real>(k) * kTwoPi / 4.0f;
    p.tasks.push_back(departure_at(12000.0f * std::cos(b), 12000.0f * std::sin(b), 1500.0f + 400.0f * static_cast<real>(k), b));
  }
  p.tasks.push_back(departure_at(-20000, 3000, 2000, 0));
  p.tasks.push_back(departure_at(-19000, 4200, 2100, 0.3f));  // 1.6 km away: losses
  prepare_tasks(p);
  return p;
}

int culled_pairs(const SmcProblem& p) {
  int culled = 0;
  for (int i = 0; i < p.n_aircraft(); ++i) {
    for (int j = i + 1; j < p.n_aircraft(); ++j) culled += pair_kept(p, i, j) ? 0 : 1;
  }
  return culled;
}

TEST(SeparationCulling, NoSampleOfACulledPairComesWithinTheMinima) {
  // Plans drawn anywhere inside each aircraft's envelope, under the strong wind: at every
  // step at which both aircraft of a culled pair are still inside their envelope (the
  // steps the rollouts check), they are separated.
  const SmcProblem p = busy_problem();
  const ProblemView v = p.view();
  const int n = p.n_aircraft(), h = v.model.horizon;
  // Of 153 pairs, those across the ring and between its far sides.
  ASSERT_GT(culled_pairs(p), n * (n - 1) / 8);
  std::printf("culled %d of %d pairs; wind bound %.1f m/s\n", culled_pairs(p), n * (n - 1) / 2,
              wind_speed_bound_mps(v.wind, h));
  const SeparationMinima planning = planning_minima(v.model.separation);
  std::vector<Control> plan(static_cast<std::size_t>(n * h));
  std::vector<AircraftState> trajectory(plan.size());
  std::vector<RolloutAircraft> out(static_cast<std::size_t>(n));
  RolloutRecord record;
  record.trajectory = trajectory.data();
  long long checked = 0;
  double closest_share = 1e9;  // of the culled pairs' horizontal limit
  for (std::uint32_t trial = 0; trial < 300; ++trial) {
    RngStream plans(11, RngPurpose::InitialControls, trial, 0, 0, 0);
    for (int i = 0; i < n; ++i) {
      const EnvelopeLimits e = task_envelope(v.model.envelope, v.tasks[i]);
      for (int k = 0; k < h; ++k) {
        // Half the plans hold the corners of the envelope: full power, steepest climb or dive.
        Control c = uniform_control(e, plans);
        if (trial % 2 == 0) {
          c.throttle = 1.0f;
          c.climb_rad = (i + static_cast<int>(trial)) % 4 < 2 ? e.climb_max_rad : e.climb_min_rad;
        }
        plan[static_cast<std::size_t>(i * h + k)] = c;
      }
    }
    for (std::uint32_t sample = 0; sample < 8; ++sample) {
      RngStream rng(11, RngPurpose::Disturbance, trial, 1, 0, sample);
      rollout_sample(v, plan.data(), &rng, out.data(), record);
      for (int i = 0; i < n; ++i) {
        for (int j = i + 1; j < n; ++j) {
          if (pair_kept(p, i, j)) continue;
          for (int k = 0; k < h; ++k) {
            auto inside = [&](int a) {  // every state up to k inside the envelope
              for (int q = 0; q <= k; ++q) {
                const AircraftState& s = trajectory[static_cast<std::size_t>(a * h + q)];
                if (check_state_envelope(task_state_envelope(v.model.envelope, v.tasks[a]), s,
                                         v.perf[0].oew_kg) != 0u) {
                  return false;
                }
              }
              return true;
            };
            if (!inside(i) || !inside(j)) break;
            const AircraftState& a = trajectory[static_cast<std::size_t>(i * h + k)];
            const AircraftState& b = trajectory[static_cast<std::size_t>(j * h + k)];
            ASSERT_TRUE(separated(planning, a, b)) << "pair " << i << "-" << j << " step " << k << " trial " << trial;
            closest_share = std::min(closest_share, horizontal_distance_m(a, b) / horizontal_limit_m(p, i, j));
            ++checked;
          }
        }
      }
    }
  }
  EXPECT_GT(checked, 100000);
  std::printf("culled pairs' steps checked: %lld, closest at %.2f of their culling distance\n", checked, closest_share);
}

TEST(SeparationCulling, PlansAndWeightsAreBitForBitThoseOfCheckingEveryPair) {
  SmcProblem culled = busy_problem();
  SmcProblem every = culled;
  every.model.separation.cull_distant_pairs = false;
  prepare_tasks(every);
  ASSERT_GT(culled_pairs(culled), 0);
  ASSERT_EQ(culled_pairs(every), 0);
  SmcSettings s;
  s.particles = 384;
  s.iterations = 5;
  s.seed = 5;
  CpuBackend a(2), b(2);
  ASSERT_TRUE(a.load(culled, s, 3, {}, {}).ok);
  ASSERT_TRUE(b.load(every, s, 3, {}, {}).ok);
  ASSERT_TRUE(a.evaluate(1, 24).ok);
  ASSERT_TRUE(b.evaluate(1, 24).ok);
  ASSERT_EQ(a.log_weights().size(), b.log_weights().size());
  EXPECT_EQ(0, std::memcmp(a.log_weights().data(), b.log_weights().data(), a.log_weights().size() * sizeof(double)));
  EXPECT_EQ(0, std::memcmp(a.survival().data(), b.survival().data(), a.survival().size() * sizeof(double)));
  // The close pair's separation is what decides: some particles lose it.
  const std::size_t n = static_cast<std::size_t>(culled.n_aircraft());
  int lost = 0;
  for (std::size_t l = 0; l < static_cast<std::size_t>(s.particles); ++l) {
    lost += std::isinf(a.log_weights()[l * n + n - 1]) ? 1 : 0;
  }
  EXPECT_GT(lost, 0);
  const SmcResult ra = run_smc(a, culled, s, 3, {}, {});
  const SmcResult rb = run_smc(b, every, s, 3, {}, {});
  ASSERT_TRUE(ra.status.ok && rb.status.ok);
  EXPECT_EQ(ra.best.particle, rb.best.particle);
  ASSERT_EQ(ra.best.controls.size(), rb.best.controls.size());
  EXPECT_EQ(0, std::memcmp(ra.best.controls.data(), rb.best.controls.data(), ra.best.controls.size() * sizeof(Control)));
}

}  // namespace
}  // namespace tma
