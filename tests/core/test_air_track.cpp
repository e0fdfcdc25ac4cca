// The wind-free track (rollout.hpp air_track, dynamics.hpp AirStep): the backends compute the
// part of a step the wind does not touch once per particle and aircraft, and every sample
// reuses it while its configuration agrees. Rollouts that reuse it must be the rollouts that
// compute every step, bit for bit, including the samples the wind takes off the track.
#include <gtest/gtest.h>

#include <vector>

#include "core/dynamics.hpp"
#include "core/performance.hpp"
#include "core/philox.hpp"
#include "core/rollout.hpp"
#include "core/smc_problem.hpp"

namespace tma {
namespace {

constexpr int kSamples = 64;

/// Runway 27 at (1500, 0), landed westbound. Aircraft 0 is a slow arrival on the extended
/// centreline whose first step ends 1 m outside the 20 km approach-configuration distance
/// in calm air: the i.i.d. wind puts about half of the samples inside (flaps from step 1,
/// off the track) and leaves the rest outside (on it). Aircraft 1 is a fast arrival and
/// aircraft 2 a departure: their configuration never depends on the wind.
SmcProblem approach_problem(std::vector<Control>& controls) {
  SmcProblem p;
  p.perf = {a320_performance()};
  p.arrival_runway = make_runway_frame(1500.0f, 0.0f, kPi);
  WindSettings w;
  w.kind = WindKind::IidGaussian;
  w.iid_sigma_mps = 2.0f;
  p.wind = WindField(w, p.model);
  AircraftTask slow;
  slow.initial = AircraftState{1500.0f + 21000.0f, 0.0f, 1000.0f, 95.0f, kPi, 60000.0f};
  AircraftTask fast = slow;
  fast.initial = AircraftState{0.0f, 15000.0f, 2500.0f, 140.0f, -0.5f * kPi, 62000.0f};
  AircraftTask departure;
  departure.role = Role::Departure;
  departure.initial = AircraftState{-3000.0f, -8000.0f, 1500.0f, 120.0f, kPi, 70000.0f};
  departure.desired_bearing_rad = kPi;
  p.tasks = {slow, fast, departure};
  prepare_tasks(p);
  const int h = p.model.horizon;
  controls.assign(static_cast<std::size_t>(3 * h), Control{0.1f, 0.0f, 0.0f});
  for (int k = 0; k < h; ++k) controls[static_cast<std::size_t>(2 * h + k)] = Control{0.9f, 0.1f, 5.0f * kDegToRad};
  // Move the slow arrival so that its calm-air first step ends 1 m outside the distance.
  std::vector<AirTrackStep> track(static_cast<std::size_t>(h));
  air_track(p.view(), 0, controls.data(), nullptr, track.data());
  const real after_first_x = p.tasks[0].initial.x_m + p.model.dt_s * track[0].air.air_east_mps;
  p.tasks[0].initial.x_m += 1500.0f + p.model.approach.distance_m + 1.0f - after_first_x;
  return p;
}

TEST(AirTrack, RolloutsThatReuseTheTrackAreTheRolloutsThatComputeEveryStep) {
  std::vector<Control> controls;
  const SmcProblem p = approach_problem(controls);
  const ProblemView pv = p.view();
  const int n = p.n_aircraft(), h = p.model.horizon;
  std::vector<AirTrackStep> tracks(static_cast<std::size_t>(n * h));
  for (int i = 0; i < n; ++i) air_track(pv, i, controls.data(), nullptr, &tracks[static_cast<std::size_t>(i * h)]);
  int left_track = 0;
  for (int sample = 0; sample < kSamples; ++sample) {
    std::vector<RolloutAircraft> plain(static_cast<std::size_t>(n)), reused(static_cast<std::size_t>(n));
    std::vector<AircraftState> plain_traj(static_cast<std::size_t>(n * h));
    std::vector<AircraftState> reused_traj(plain_traj.size());
    RngStream a(5, RngPurpose::Disturbance, 1, 1, 0, static_cast<std::uint32_t>(sample));
    RngStream b(5, RngPurpose::Disturbance, 1, 1, 0, static_cast<std::uint32_t>(sample));
    rollout_sample(pv, controls.data(), &a, plain.data(), RolloutRecord{plain_traj.data(), nullptr});
    rollout_sample(pv, controls.data(), &b, reused.data(), RolloutRecord{reused_traj.data(), nullptr}, nullptr,
                   tracks.data());
    for (int i = 0; i < n; ++i) {
      EXPECT_EQ(plain[i].total, reused[i].total) << "sample " << sample << " aircraft " << i;
      EXPECT_EQ(plain[i].violations, reused[i].violations) << "sample " << sample << " aircraft " << i;
      EXPECT_EQ(plain[i].landed_step, reused[i].landed_step) << "sample " << sample << " aircraft " << i;
      EXPECT_EQ(plain[i].feasible_steps, reused[i].feasible_steps) << "sample " << sample << " aircraft " << i;
    }
    for (std::size_t at = 0; at < plain_traj.size(); ++at) {
      ASSERT_EQ(plain_traj[at].x_m, reused_traj[at].x_m) << "sample " << sample << " entry " << at;
      ASSERT_EQ(plain_traj[at].y_m, reused_traj[at].y_m) << "sample " << sample << " entry " << at;
      ASSERT_EQ(plain_traj[at].tas_mps, reused_traj[at].tas_mps) << "sample " << sample << " entry " << at;
      ASSERT_EQ(plain_traj[at].mass_kg, reused_traj[at].mass_kg) << "sample " << sample << " entry " << at;
    }
    // Did this sample's slow arrival fly step 1 in another configuration than the track?
    const AeroConfig own = aero_config_for(p.model.approach, Role::Arrival, p.arrival_runway, plain_traj[0]);
    left_track += own != tracks[1].config;
  }
  // Both paths ran: samples that follow the track throughout and samples the wind took off it.
  EXPECT_GT(left_track, kSamples / 8);
  EXPECT_LT(left_track, kSamples - kSamples / 8);
}

}  // namespace
}  // namespace tma
