// The CUDA backend against the CPU backend (both float32, same counter-based random
// numbers): each model function, the per-(particle, aircraft) weights, and the whole
// optimiser's plan quality. Skipped, with the reason, where there is no GPU.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <random>
#include <string>
#include <tuple>

#include "core/cpu_backend.hpp"
#include "core/entry_states.hpp"
#include "core/performance.hpp"
#include "core/rollout.hpp"
#include "core/separation_partners.hpp"
#include "core/smc_optimiser.hpp"
#include "gpu/cuda_backend.hpp"
#include "model_probe.hpp"

namespace tma {
namespace {

#define SKIP_WITHOUT_GPU()                                             \
  do {                                                                 \
    std::string why;                                                   \
    if (!gpu::cuda_device_available(0, why)) GTEST_SKIP() << why;      \
  } while (0)

bool close_rel(double a, double b, double rel, double abs_floor) {
  return std::fabs(a - b) <= rel * std::max(std::fabs(a), std::fabs(b)) + abs_floor;
}

/// Asserts a backend call succeeded, printing the backend's reason when it did not.
#define ASSERT_OK(call)                                               \
  do {                                                                 \
    const BackendStatus status_ = (call);                              \
    ASSERT_TRUE(status_.ok) << status_.reason;                         \
  } while (0)

TEST(GpuModel, EveryModelFunctionMatchesTheCpu) {
  SKIP_WITHOUT_GPU();
  const PerformanceParams p = a320_performance();
  ModelSettings m;
  const RunwayFrame f = make_runway_frame(1621.7f, 355.4f, compass_deg_to_chi(257.64f));
  std::mt19937 gen(42);
  auto U = [&](float a, float b) { return std::uniform_real_distribution<float>(a, b)(gen); };
  std::vector<gpu_test::ProbeInput> in(20000);
  for (auto& x : in) {
    x.state = AircraftState{U(-40000, 40000), U(-40000, 40000), U(150, 11000), U(70, 180), U(-3.14f, 3.14f), U(45000, 78000)};
    x.control = Control{U(-1, 1), U(-0.43f, 0.43f), U(-0.1f, 0.17f)};  // below 0: speed brakes
    x.wind = Wind{U(-20, 20), U(-20, 20)};
    x.desired_bearing_rad = U(-3.14f, 3.14f);
  }
  std::vector<gpu_test::ProbeOutput> dev;
  std::string why;
  ASSERT_TRUE(gpu_test::probe_device(p, m, f, in, dev, why)) << why;
  int landed_mismatch = 0, envelope_mismatch = 0;
  for (std::size_t i = 0; i < in.size(); ++i) {
    const gpu_test::ProbeOutput h = gpu_test::probe_host(p, m, f, in[i]);
    const gpu_test::ProbeOutput& d = dev[i];
    // float32 with different libm and fused multiply-adds: a few ulps per operation.
    ASSERT_TRUE(close_rel(h.next.x_m, d.next.x_m, 1e-5, 1e-2)) << i;
    ASSERT_TRUE(close_rel(h.next.y_m, d.next.y_m, 1e-5, 1e-2)) << i;
    ASSERT_TRUE(close_rel(h.next.z_m, d.next.z_m, 1e-5, 1e-2)) << i;
    ASSERT_TRUE(close_rel(h.next.tas_mps, d.next.tas_mps, 1e-5, 1e-3)) << i;
    ASSERT_TRUE(close_rel(h.next.mass_kg, d.next.mass_kg, 1e-6, 1e-2)) << i;
    ASSERT_LT(std::fabs(wrap_pi(h.next.chi_rad - d.next.chi_rad)), 1e-4f) << i;
    ASSERT_TRUE(close_rel(h.thrust_idle_n, d.thrust_idle_n, 1e-5, 1e-2)) << i;
    ASSERT_TRUE(close_rel(h.thrust_max_n, d.thrust_max_n, 1e-5, 1e-2)) << i;
    ASSERT_TRUE(close_rel(h.drag_n, d.drag_n, 1e-5, 1e-2)) << i;
    ASSERT_TRUE(close_rel(h.fuel_kgps, d.fuel_kgps, 1e-5, 1e-6)) << i;
    ASSERT_LT(std::fabs(wrap_pi(h.flow_heading - d.flow_heading)), 1e-4f) << i;
    ASSERT_TRUE(close_rel(h.flow_distance_m, d.flow_distance_m, 1e-4, 1e-1)) << i;
    for (auto [a, b] : {std::pair{h.heading_score, d.heading_score}, {h.descent_score, d.descent_score},
                        {h.bearing_score, d.bearing_score}, {h.speed_score, d.speed_score},
                        {h.altitude_score, d.altitude_score}}) {
      ASSERT_NEAR(a, b, 1e-4f) << i;
    }
    landed_mismatch += h.landed != d.landed;
    envelope_mismatch += h.envelope != d.envelope;
  }
  // Threshold decisions may flip only for inputs within rounding of a limit.
  EXPECT_LE(landed_mismatch, 2);
  EXPECT_LE(envelope_mismatch, 2);
}

/// The flyable formulation of config/solver/{cpu,test}.yaml (issue 15): intercept guidance,
/// reference profile, progress terms (both roles) and smoothness terms, climb limits by phase, control change
/// limits, and a control flown now for every aircraft.
ModelSettings flyable_model() {
  ModelSettings m;
  m.flow.kind = FlowKind::Intercept;
  m.flow.join_distance_m = 14000;
  m.flow.turn_radius_m = 3000;
  m.profile.enabled = true;
  m.envelope.arrival_climb_max_rad = 0;
  m.envelope.departure_climb_min_rad = 0;
  m.envelope.climb_change_max_rad = 1.0f * kDegToRad;
  m.envelope.bank_change_max_rad = 10.0f * kDegToRad;
  m.envelope.throttle_change_max = 0.3f;
  m.envelope.arrival_speed_brake_max = 1.0f;  // arrivals may plan with the speed brakes
  m.arrival_weights = ArrivalWeights{0.25f, 0.25f, 0.10f, 0.15f, 0.15f, 0.10f};
  m.departure_weights = DepartureWeights{0.30f, 0.10f, 0.25f, 0.15f, 0.10f, 0.10f};
  m.scales.speed_mps = 25;
  m.flow.stretch_max_m = 30000;  // fleet() enters its first arrival high: a stretched path
  m.departure_fuel.net_of_energy = true;
  return m;
}

SmcProblem fleet(int arrivals, int departures, const WindGridSettings& grid = WindGridSettings{},
                 const ModelSettings& model = ModelSettings{}) {
  SmcProblem p;
  p.model = model;
  p.perf = {a320_performance()};
  Airport ap;
  ap.tma_radius_m = 30000;
  ap.runways.push_back(Runway{"27", 1500, 0, kPi, 3000});
  ap.arrival_runway = ap.departure_runway = "27";
  p.arrival_runway = ap.runway("27").frame();
  WindSettings w;
  w.kind = WindKind::Correlated;
  w.correlation.time_scale_s = 30;  // short scales: a field that really varies
  w.correlation.beta_per_m = 1e-4f;
  w.grid = grid;
  p.wind = WindField(w, p.model);
  for (int i = 0; i < arrivals; ++i) {
    AircraftTask t;
    t.initial = arrival_entry_state(ap, p.model, p.perf[0], 40.0f + 25.0f * i);
    p.tasks.push_back(t);
  }
  for (int i = 0; i < departures; ++i) {
    AircraftTask t;
    t.role = Role::Departure;
    t.initial = departure_entry_state(ap, p.perf[0]);
    t.initial.x_m -= 7000.0f * i;
    t.initial.z_m += 400.0f * i;
    t.desired_bearing_rad = 1.0f + 0.7f * i;
    p.tasks.push_back(t);
  }
  if (p.model.profile.enabled) {  // the flyable formulation: a control flown now
    for (std::size_t i = 0; i < p.tasks.size(); ++i) {
      AircraftTask& t = p.tasks[i];
      t.previous_control = Control{0.3f, 0.02f * static_cast<real>(i % 5), t.role == Role::Arrival ? -0.03f : 0.05f};
      t.has_previous = i % 4 != 3;  // and one in four without one
    }
    if (arrivals > 0) p.tasks[0].initial.z_m += 1200.0f;  // above its profile: path_stretch.hpp
  }
  prepare_tasks(p);
  if (p.model.flow.stretch_max_m > 0.0f && arrivals > 0) {
    EXPECT_GT(p.tasks[0].join_extension_m, 0.0f) << "the high arrival's path is not stretched: nothing tested";
  }
  return p;
}

// A small fleet and one over a warp's width of aircraft (two aircraft a thread), arrivals and
// departures.
class GpuWeights : public ::testing::TestWithParam<std::tuple<int, int>> {};

/// Both backends evaluate the very same controls with the same disturbances for two
/// iterations: at least 99.9 % of the feasibility flags agree and every log-weight that is
/// finite on both agrees to 1e-4 relative. `separation_fraction` gets the fraction of the
/// first iteration's (particle, aircraft) nominal rollouts that lose separation (CPU).
void expect_weights_match(const SmcProblem& p, double* separation_fraction, bool hold_initial_controls = false) {
  SmcSettings s;
  s.hold_initial_controls = hold_initial_controls;
  s.particles = p.n_aircraft() > 32 ? 1024 : 4096;
  s.iterations = 3;
  CpuBackend cpu(0);
  gpu::CudaBackend gpu_backend;
  EXPECT_TRUE(gpu_backend.status().ok) << gpu_backend.status().reason;
  if (!gpu_backend.status().ok) return;
  ASSERT_TRUE(cpu.load(p, s, 3, {}, {}).ok);
  ASSERT_OK(gpu_backend.load(p, s, 3, {}, {}));
  // Initial controls come from the same streams: equal to float rounding.
  std::vector<Control> gc;
  ASSERT_OK(gpu_backend.download_controls(gc));
  ASSERT_EQ(gc.size(), cpu.controls().size());
  for (std::size_t i = 0; i < gc.size(); ++i) {
    ASSERT_NEAR(gc[i].throttle, cpu.controls()[i].throttle, 1e-6f);
    ASSERT_NEAR(gc[i].bank_rad, cpu.controls()[i].bank_rad, 1e-6f);
    ASSERT_NEAR(gc[i].climb_rad, cpu.controls()[i].climb_rad, 1e-6f);
  }
  for (int iteration : {1, 2}) {
    // Feed both the very same controls, then evaluate with the same disturbances.
    ASSERT_OK(gpu_backend.upload_controls(cpu.controls()));
    const int samples = s.schedule.samples(iteration);
    ASSERT_TRUE(cpu.evaluate(iteration, samples).ok);
    ASSERT_OK(gpu_backend.evaluate(iteration, samples));
    std::vector<double> glw;
    ASSERT_OK(gpu_backend.download_log_weights(glw));
    const std::vector<double>& clw = cpu.log_weights();
    ASSERT_EQ(glw.size(), clw.size());
    std::size_t agree = 0, both = 0, close = 0, feasible = 0;
    for (std::size_t i = 0; i < clw.size(); ++i) {
      const bool fc = std::isfinite(clw[i]), fg = std::isfinite(glw[i]);
      agree += fc == fg;
      feasible += fc;
      if (fc && fg) {
        ++both;
        close += std::fabs(clw[i] - glw[i]) <= 1e-4 * std::fabs(clw[i]) + 1e-9;
      }
    }
    EXPECT_GE(static_cast<double>(agree), 0.999 * clw.size()) << "iteration " << iteration;
    EXPECT_GT(feasible, clw.size() / 20) << "too few feasible weights to compare";
    if (iteration == 1) {
      std::vector<RolloutAircraft> out(static_cast<std::size_t>(p.n_aircraft()));
      std::size_t lost = 0;
      const std::size_t stride = static_cast<std::size_t>(p.n_aircraft() * p.model.horizon);
      for (int l = 0; l < s.particles; ++l) {
        rollout_sample(p.view(), cpu.controls().data() + static_cast<std::size_t>(l) * stride, nullptr, out.data());
        for (const RolloutAircraft& o : out) lost += (o.violations & kViolSeparation) != 0;
      }
      *separation_fraction = static_cast<double>(lost) / static_cast<double>(clw.size());
    }
    EXPECT_EQ(close, both) << "iteration " << iteration << ": " << (both - close) << " of " << both << " differ";
    ASSERT_TRUE(cpu.resample_and_perturb(iteration).ok);
  }
}

TEST_P(GpuWeights, MatchTheCpuForTheSameControlsAndRandomNumbers) {
  SKIP_WITHOUT_GPU();
  const auto [arrivals, departures] = GetParam();
  double lost = 0.0;
  expect_weights_match(fleet(arrivals, departures), &lost);
}

// Each departure with a twin straight above it, 280 m higher (inside the 1,000 ft minimum):
// random climb controls open the gap in some particles and not others, so the separation
// checks decide many weights, and both backends must decide them alike.
TEST(GpuWeights, MatchTheCpuWhereSeparationDecides) {
  SKIP_WITHOUT_GPU();
  SmcProblem p = fleet(2, 3);
  for (int d = 0; d < 3; ++d) {
    AircraftTask twin = p.tasks[static_cast<std::size_t>(2 + d)];
    twin.initial.z_m += 280.0f;
    p.tasks.push_back(twin);
  }
  prepare_tasks(p);
  double lost = 0.0;
  expect_weights_match(p, &lost);
  EXPECT_GT(lost, 0.1) << "too few separation losses to test the checks";
  EXPECT_LT(lost, 0.7) << "separation lost nearly everywhere: the checks decide nothing";
}

// Wind grids other than the default 2 x 2 x 2: 3 x 3 x 1 has 9 nodes, so every other step's
// normals start on an odd pair of the stream and are drawn pair by pair (wind_draw_quad);
// 4 x 4 x 4 is the largest grid, whose factors take 16 KB of the block's shared memory.
TEST(GpuWeights, MatchTheCpuOnOddAndLargestWindGrids) {
  SKIP_WITHOUT_GPU();
  for (const WindGridSettings& grid : {WindGridSettings{3, 3, 1}, WindGridSettings{4, 4, 4}}) {
    SCOPED_TRACE("grid " + std::to_string(grid.nx) + " x " + std::to_string(grid.ny) + " x " + std::to_string(grid.nz));
    double lost = 0.0;
    expect_weights_match(fleet(4, 3, grid), &lost);
  }
}

// The flyable formulation: the new terms, the phase and change limits on the controls
// (both backends project every particle alike) and the held initial controls.
TEST(GpuWeights, MatchTheCpuWithTheFlyableFormulation) {
  SKIP_WITHOUT_GPU();
  for (bool hold : {false, true}) {
    SCOPED_TRACE(hold ? "held initial controls" : "per-step initial controls");
    double lost = 0.0;
    expect_weights_match(fleet(4, 3, WindGridSettings{}, flyable_model()), &lost, hold);
  }
}

// Pair culling (core/separation_culling.hpp) on the GPU: the kernel walks each aircraft's
// kept partners instead of every pair, and its weights, survival and resampled plans are
// bit for bit those of checking every pair, with one aircraft a thread and with two (over
// a warp's width of aircraft). Across the ring of arrivals pairs are culled.
TEST(GpuWeights, CulledPairsGiveTheWeightsOfCheckingEveryPair) {
  SKIP_WITHOUT_GPU();
  for (auto [arrivals, departures] : {std::pair{12, 4}, std::pair{17, 17}}) {
    SCOPED_TRACE(std::to_string(arrivals) + " arrivals, " + std::to_string(departures) + " departures");
    const SmcProblem culled = fleet(arrivals, departures);
    SmcProblem every = culled;
    every.model.separation.cull_distant_pairs = false;
    prepare_tasks(every);
    int pairs_culled = 0;
    const ProblemView v = culled.view();
    for (int i = 0; i < v.n_aircraft; ++i) {
      for (int j = i + 1; j < v.n_aircraft; ++j) pairs_culled += checks_pair(v, i, j) ? 0 : 1;
    }
    ASSERT_GT(pairs_culled, 0) << "nothing culled: nothing tested";
    std::printf("%d of %d pairs culled\n", pairs_culled, v.n_aircraft * (v.n_aircraft - 1) / 2);
    SmcSettings s;
    s.particles = 2048;
    gpu::CudaBackend a, b;
    ASSERT_OK(a.load(culled, s, 3, {}, {}));
    ASSERT_OK(b.load(every, s, 3, {}, {}));
    for (int iteration : {1, 2, 3}) {
      const int samples = s.schedule.samples(iteration);
      ASSERT_OK(a.evaluate(iteration, samples));
      ASSERT_OK(b.evaluate(iteration, samples));
      std::vector<double> wa, wb;
      ASSERT_OK(a.download_log_weights(wa));
      ASSERT_OK(b.download_log_weights(wb));
      ASSERT_EQ(wa.size(), wb.size());
      EXPECT_EQ(0, std::memcmp(wa.data(), wb.data(), wa.size() * sizeof(double))) << "iteration " << iteration;
      ASSERT_OK(a.resample_and_perturb(iteration));
      ASSERT_OK(b.resample_and_perturb(iteration));
      std::vector<Control> ca, cb;
      ASSERT_OK(a.download_controls(ca));
      ASSERT_OK(b.download_controls(cb));
      ASSERT_EQ(ca.size(), cb.size());
      EXPECT_EQ(0, std::memcmp(ca.data(), cb.data(), ca.size() * sizeof(Control))) << "iteration " << iteration;
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Fleets, GpuWeights,
                         ::testing::Values(std::tuple{4, 3}, std::tuple{17, 17}));

double plan_score(const SmcProblem& p, const BestParticle& b, int* failed) {
  std::vector<RolloutAircraft> out(static_cast<std::size_t>(p.n_aircraft()));
  rollout_sample(p.view(), b.controls.data(), nullptr, out.data());
  double sum = 0;
  *failed = 0;
  for (const RolloutAircraft& o : out) {
    sum += o.total;
    *failed += o.violations != 0;
  }
  return sum / p.n_aircraft();
}

TEST(GpuBackend, WholeOptimiserReachesTheCpuPlanQuality) {
  SKIP_WITHOUT_GPU();
  for (auto [a, d] : {std::pair{1, 0}, {0, 1}, {2, 2}, {3, 3}}) {
    const SmcProblem p = fleet(a, d);
    SmcSettings s;
    s.particles = 2048;
    s.iterations = 20;
    CpuBackend cpu(0);
    gpu::CudaBackend gpu_backend;
    const SmcResult rc = run_smc(cpu, p, s, 0, {}, {});
    const SmcResult rg = run_smc(gpu_backend, p, s, 0, {}, {});
    ASSERT_TRUE(rc.status.ok && rg.status.ok) << rg.status.reason;
    EXPECT_EQ(rg.iterations_done, 20);
    EXPECT_EQ(rg.rollouts, rc.rollouts);
    int fc = 0, fg = 0;
    const double sc = plan_score(p, rc.best, &fc), sg = plan_score(p, rg.best, &fg);
    EXPECT_LE(fg, fc) << a << " arrivals, " << d << " departures";
    EXPECT_GT(sg, sc - 0.02) << a << " arrivals, " << d << " departures: GPU " << sg << " CPU " << sc;
  }
}

// The XORWOW option (the report's generator) draws other numbers than the CPU, so no weight
// is compared with the CPU's. For the same controls its weights are not the Philox ones (the
// option is in use) but about as many are feasible, and the whole optimiser reaches the
// CPU's plan quality with it.
// FinalSelection::BestOfIterations on the device: each competing iteration's best comes
// back with its survival, the stall stop ends the run, and the plan is as good as the CPU's.
TEST(GpuBackend, BestOfIterationsReachesTheCpuPlanQuality) {
  SKIP_WITHOUT_GPU();
  const SmcProblem p = fleet(3, 3);
  SmcSettings s;
  s.particles = 2048;
  s.iterations = 40;
  s.final_selection = FinalSelection::BestOfIterations;
  s.incumbent_min_samples = 8;
  s.stop_after_stalled_iterations = 6;
  CpuBackend cpu(0);
  gpu::CudaBackend gpu_backend;
  const SmcResult rc = run_smc(cpu, p, s, 0, {}, {});
  const SmcResult rg = run_smc(gpu_backend, p, s, 0, {}, {});
  ASSERT_TRUE(rc.status.ok && rg.status.ok) << rg.status.reason;
  ASSERT_EQ(rg.best.survival.size(), static_cast<std::size_t>(p.n_aircraft()));
  int fc = 0, fg = 0;
  const double sc = plan_score(p, rc.best, &fc), sg = plan_score(p, rg.best, &fg);
  std::printf("CPU: %d iterations, score %.4f; GPU: %d iterations, score %.4f\n", rc.iterations_done, sc,
              rg.iterations_done, sg);
  EXPECT_LE(fg, fc);
  EXPECT_GT(sg, sc - 0.02);
}

TEST(GpuBackend, XorwowDisturbancesReachTheCpuPlanQuality) {
  SKIP_WITHOUT_GPU();
  gpu::CudaBackendSettings xorwow_settings;
  xorwow_settings.disturbances = gpu::DisturbanceGenerator::Xorwow;
  {
    const SmcProblem p = fleet(4, 3);
    SmcSettings s;
    s.particles = 4096;
    gpu::CudaBackend philox;
    gpu::CudaBackend xorwow(xorwow_settings);
    ASSERT_OK(philox.load(p, s, 3, {}, {}));
    ASSERT_OK(xorwow.load(p, s, 3, {}, {}));
    std::vector<Control> controls;
    ASSERT_OK(philox.download_controls(controls));
    ASSERT_OK(xorwow.upload_controls(controls));
    const int samples = s.schedule.samples(1);
    ASSERT_OK(philox.evaluate(1, samples));
    ASSERT_OK(xorwow.evaluate(1, samples));
    std::vector<double> wp, wx;
    ASSERT_OK(philox.download_log_weights(wp));
    ASSERT_OK(xorwow.download_log_weights(wx));
    ASSERT_EQ(wp.size(), wx.size());
    std::size_t feasible_p = 0, feasible_x = 0, both = 0, differ = 0;
    for (std::size_t i = 0; i < wp.size(); ++i) {
      feasible_p += std::isfinite(wp[i]);
      feasible_x += std::isfinite(wx[i]);
      if (std::isfinite(wp[i]) && std::isfinite(wx[i])) {
        ++both;
        differ += wp[i] != wx[i];
      }
    }
    ASSERT_GT(both, wp.size() / 20);
    EXPECT_GT(differ, both * 9 / 10) << "XORWOW weights equal the Philox ones: the option is not in use";
    EXPECT_NEAR(static_cast<double>(feasible_x), static_cast<double>(feasible_p), 0.05 * wp.size());
  }
  for (auto [a, d] : {std::pair{2, 2}, {3, 3}}) {
    const SmcProblem p = fleet(a, d);
    SmcSettings s;
    s.particles = 2048;
    s.iterations = 20;
    CpuBackend cpu(0);
    gpu::CudaBackend xorwow(xorwow_settings);
    const SmcResult rc = run_smc(cpu, p, s, 0, {}, {});
    const SmcResult rg = run_smc(xorwow, p, s, 0, {}, {});
    ASSERT_TRUE(rc.status.ok && rg.status.ok) << rg.status.reason;
    EXPECT_EQ(rg.rollouts, rc.rollouts);
    int fc = 0, fg = 0;
    const double sc = plan_score(p, rc.best, &fc), sg = plan_score(p, rg.best, &fg);
    EXPECT_LE(fg, fc) << a << " arrivals, " << d << " departures";
    EXPECT_GT(sg, sc - 0.02) << a << " arrivals, " << d << " departures: XORWOW " << sg << " CPU " << sc;
  }
}

TEST(GpuBackend, BadDeviceIsAStatusNotAnExit) {
  gpu::CudaBackend b(gpu::CudaBackendSettings{63, 256});
  EXPECT_FALSE(b.status().ok);
  EXPECT_FALSE(b.status().reason.empty());
  SmcProblem p = fleet(1, 0);
  EXPECT_FALSE(b.load(p, SmcSettings{}, 0, {}, {}).ok);
}

}  // namespace
}  // namespace tma
