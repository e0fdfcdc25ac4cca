// The same seed gives the same result bit for bit, whatever the thread count.
#include <gtest/gtest.h>

#include <cstring>

#include "core/cpu_backend.hpp"
#include "core/entry_states.hpp"
#include "core/mpc_controller.hpp"
#include "core/performance.hpp"
#include "core/smc_optimiser.hpp"

namespace tma {
namespace {

SmcProblem three_aircraft() {
  SmcProblem p;
  p.perf = {a320_performance()};
  p.arrival_runway = make_runway_frame(1500, 0, kPi);
  WindSettings w;
  w.kind = WindKind::Correlated;
  p.wind = WindField(w, p.model);
  Airport ap;
  ap.runways.push_back(Runway{"27", 1500, 0, kPi, 3000});
  ap.arrival_runway = ap.departure_runway = "27";
  for (real b : {60.0f, 120.0f}) {
    AircraftTask t;
    t.initial = arrival_entry_state(ap, p.model, p.perf[0], b);
    p.tasks.push_back(t);
  }
  AircraftTask d;
  d.role = Role::Departure;
  d.initial = departure_entry_state(ap, p.perf[0]);
  d.desired_bearing_rad = 0.5f;
  p.tasks.push_back(d);
  prepare_tasks(p);
  return p;
}

SmcResult run_with_threads(int threads) {
  SmcSettings s;
  s.particles = 300;
  s.iterations = 6;
  s.seed = 99;
  CpuBackend backend(threads);
  return run_smc(backend, three_aircraft(), s, 7, {}, {});
}

TEST(Determinism, SameSeedSameBitsForAnyThreadCount) {
  const SmcResult a = run_with_threads(1);
  const SmcResult b = run_with_threads(2);
  const SmcResult c = run_with_threads(5);
  ASSERT_TRUE(a.status.ok && b.status.ok && c.status.ok);
  for (const SmcResult* r : {&b, &c}) {
    EXPECT_EQ(r->best.particle, a.best.particle);
    ASSERT_EQ(r->best.controls.size(), a.best.controls.size());
    EXPECT_EQ(0, std::memcmp(r->best.controls.data(), a.best.controls.data(), a.best.controls.size() * sizeof(Control)));
    EXPECT_EQ(0, std::memcmp(r->best.log_weight.data(), a.best.log_weight.data(), a.best.log_weight.size() * sizeof(double)));
  }
}

TEST(Determinism, DifferentSeedsExploreDifferently) {
  SmcSettings s;
  s.particles = 300;
  s.iterations = 3;
  CpuBackend b1(2), b2(2);
  s.seed = 1;
  const SmcResult a = run_smc(b1, three_aircraft(), s, 0, {}, {});
  s.seed = 2;
  const SmcResult b = run_smc(b2, three_aircraft(), s, 0, {}, {});
  EXPECT_NE(0, std::memcmp(a.best.controls.data(), b.best.controls.data(), a.best.controls.size() * sizeof(Control)));
}

}  // namespace
}  // namespace tma
