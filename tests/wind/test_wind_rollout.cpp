// The wind inside a rollout: the predicted steps read the nominal wind at the update's start
// time plus k dt; with sigma = 0 a sampled rollout is the nominal one bit for bit; and a copy
// of an SmcProblem carries its own wind arrays; and the realisation drawn as the GPU's lanes
// draw it (normals by counter, rows in any order) is the CPU's, bit for bit.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <vector>

#include "core/performance.hpp"
#include "core/philox.hpp"
#include "core/rollout.hpp"
#include "core/smc_problem.hpp"
#include "core/wind_disturbance.hpp"
#include "core/wind_field.hpp"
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

// The GPU's rollout kernel spreads one realisation over a particle's warps: each draws some
// quads of a step's normals (wind_draw_quad: a Philox block for two pairs where it can, pair
// by pair where the step starts on an odd pair) and updates some nodes' rows from a lower
// triangle of each factor whose rows are padded with zeros to a multiple of four entries,
// reading as many normals (past the last one, the kernel's padding: any finite value). Drawn that way
// here (quads and nodes visited backwards, as no single warp would), every step's node values
// equal wind_begin / wind_advance's exactly: for the correlated grid of 18 nodes, one of 9
// (odd: every other step starts on an odd pair) and the i.i.d. field.
TEST(WindRollout, RealisationDrawnByQuadAndRowIsTheSequentialOneBitForBit) {
  WindSettings iid = test::short_scale_wind();
  iid.kind = WindKind::IidGaussian;
  WindSettings odd = test::short_scale_wind();
  odd.grid.nz = 1;
  for (const WindSettings& settings : {test::short_scale_wind(), odd, iid}) {
    const WindField field(settings, test::default_model());
    const WindModel m = field.view();
    RngStream sequential(7, RngPurpose::Disturbance, 3, 2, 11, 5);
    const RngStream by_counter(7, RngPurpose::Disturbance, 3, 2, 11, 5);
    const int rows = wind_rows(m), n = rows / 2;
    ASSERT_GT(rows, 0);
    // The factors as padded lower triangles, as the kernel keeps them in shared memory
    // (entries past a row's padded length are unused: NaN here).
    const int stride = wind_padded_row_stride(n);
    std::vector<real> q0_packed, q_packed;
    if (m.kind == WindKind::Correlated) {
      q0_packed.assign(static_cast<std::size_t>(n * stride), std::nanf(""));
      q_packed = q0_packed;
      for (int node = 0; node < n; ++node) {
        ASSERT_LE(wind_padded_row_length(node), stride);
        for (int j = 0; j < wind_padded_row_length(node); ++j) {
          q0_packed[static_cast<std::size_t>(node * stride + j)] = j <= node ? m.q0[node * n + j] : 0.0f;
          q_packed[static_cast<std::size_t>(node * stride + j)] = j <= node ? m.q[node * n + j] : 0.0f;
        }
      }
    }
    WindState expect;
    constexpr real kPadding = 1.0e3f;  // past the normals: multiplied only by the rows' zeros
    std::vector<real> normals(static_cast<std::size_t>(rows + 3), kPadding), nodes(static_cast<std::size_t>(rows), 0.0f);
    for (int k = 0; k < 6; ++k) {
      if (k == 0) wind_begin(m, sequential, expect);
      else wind_advance(m, sequential, expect);
      for (int q = wind_quads_per_step(m) - 1; q >= 0; --q) wind_draw_quad(m, by_counter, k, q, normals.data());
      for (int node = n - 1; node >= 0; --node) {
        const std::vector<real>& factor = k == 0 ? q0_packed : q_packed;
        const real* row = factor.empty() ? nullptr : factor.data() + node * stride;
        wind_node_rows_from(m, k == 0, node, n, normals.data(), row, wind_padded_row_length(node), nodes[node],
                            nodes[n + node]);
      }
      for (int r = 0; r < n; ++r) {
        ASSERT_EQ(nodes[r], expect.u_mps[r]) << "step " << k << " node " << r;
        ASSERT_EQ(nodes[n + r], expect.v_mps[r]) << "step " << k << " node " << r;
      }
    }
  }
}

}  // namespace
}  // namespace tma
