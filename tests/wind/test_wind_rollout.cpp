// The wind inside a rollout: the predicted steps read the nominal wind at the update's start
// time plus k dt; with sigma = 0 a sampled rollout is the nominal one bit for bit; and a copy
// of an SmcProblem carries its own wind arrays.
#include <gtest/gtest.h>

#include <memory>
#include <vector>

#include "core/performance.hpp"
#include "core/philox.hpp"
#include "core/rollout.hpp"
#include "core/smc_problem.hpp"
#include "wind_test_settings.hpp"

namespace tma {
namespace {

/// One departure flying east, straight, climbing gently: the wind moves only its position.
SmcProblem departure_problem(const WindSettings& wind, real start_time_s) {
  SmcProblem p;
  p.perf = {a320_performance()};
  AircraftTask t;
  t.role = Role::Departure;
  t.initial = AircraftState{0.0f, 0.0f, 1000.0f, 120.0f, 0.0f, 70000.0f};
  p.tasks = {t};
  p.wind = WindField(wind, p.model);
  p.start_time_s = start_time_s;
  prepare_tasks(p);
  return p;
}

std::vector<AircraftState> fly(const SmcProblem& p, RngStream* rng) {
  const int h = p.model.horizon;
  std::vector<Control> controls(static_cast<std::size_t>(h), Control{0.7f, 0.0f, 2.0f * kDegToRad});
  std::vector<AircraftState> traj(static_cast<std::size_t>(h));
  RolloutAircraft out[kMaxAircraft];  // as the backends size it
  rollout_sample(p.view(), controls.data(), rng, out, RolloutRecord{traj.data(), nullptr});
  return traj;
}

WindSettings ramp_forecast() {  // u rises from 0 at t = 0 to 12 m/s at t = 60 s
  WindSettings s;
  s.kind = WindKind::None;
  s.nominal.kind = NominalKind::TimeSeries;
  s.nominal.forecasts = {{0.0f, 0.0f, 0.0f}, {60.0f, 12.0f, 0.0f}};
  return s;
}

TEST(WindRollout, PredictedStepsReadTheForecastAtStartTimePlusKDt) {
  WindSettings calm;
  calm.kind = WindKind::None;
  const std::vector<AircraftState> still = fly(departure_problem(calm, 0.0f), nullptr);
  const std::vector<AircraftState> ramp0 = fly(departure_problem(ramp_forecast(), 0.0f), nullptr);
  const std::vector<AircraftState> ramp60 = fly(departure_problem(ramp_forecast(), 60.0f), nullptr);
  // Steps start at t = 0, 10, ..., 50 s: u = 0, 2, ..., 10 m/s, 30 m/s summed, times dt.
  EXPECT_NEAR(ramp0.back().x_m - still.back().x_m, 10.0f * 30.0f, 0.05f);
  // From t0 = 60 s on the forecast holds 12 m/s: 6 steps of 10 s.
  EXPECT_NEAR(ramp60.back().x_m - still.back().x_m, 6.0f * 10.0f * 12.0f, 0.05f);
  EXPECT_EQ(ramp60.back().y_m, still.back().y_m);
  EXPECT_EQ(ramp60.back().z_m, still.back().z_m);
}

TEST(WindRollout, ZeroSigmaSampledRolloutIsTheNominalOneBitForBit) {
  WindSettings s = test::short_scale_wind();
  s.correlation.sigma_by_altitude = {{0.0f, 0.0f}};
  s.nominal = ramp_forecast().nominal;
  const SmcProblem p = departure_problem(s, 20.0f);
  RngStream rng(1, RngPurpose::Disturbance, 0, 1, 0, 0);
  const std::vector<AircraftState> sampled = fly(p, &rng);
  const std::vector<AircraftState> nominal = fly(p, nullptr);
  for (std::size_t k = 0; k < sampled.size(); ++k) {
    EXPECT_EQ(sampled[k].x_m, nominal[k].x_m) << "step " << k;
    EXPECT_EQ(sampled[k].y_m, nominal[k].y_m) << "step " << k;
  }
}

TEST(WindRollout, ACopiedProblemOwnsItsWind) {
  const WindSettings s = test::short_scale_wind();
  auto original = std::make_unique<SmcProblem>(departure_problem(s, 0.0f));
  const SmcProblem copy = *original;
  RngStream rng_a(9, RngPurpose::Disturbance, 0, 1, 0, 0);
  const std::vector<AircraftState> before = fly(*original, &rng_a);
  original.reset();  // the copy must not point into freed memory
  const WindModel m = copy.view().wind;
  const real* begin = copy.wind.storage().data();
  const real* end = begin + copy.wind.storage().size();
  EXPECT_TRUE(m.q0 >= begin && m.q0 < end);
  EXPECT_TRUE(m.q >= begin && m.q < end);
  RngStream rng_b(9, RngPurpose::Disturbance, 0, 1, 0, 0);
  const std::vector<AircraftState> after = fly(copy, &rng_b);
  EXPECT_EQ(after.back().x_m, before.back().x_m);
  EXPECT_EQ(after.back().y_m, before.back().y_m);
  const std::vector<AircraftState> nominal = fly(copy, nullptr);
  EXPECT_NE(after.back().x_m, nominal.back().x_m);  // the wind did blow
}

}  // namespace
}  // namespace tma
