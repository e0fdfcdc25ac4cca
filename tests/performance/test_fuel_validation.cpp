// Fuel validation acceptance: the model driven by a recorded A320 flight (QAR, 1 Hz,
// fuel-validation/flight_a320_qar.csv) against the recorded fuel flow, over the climb and
// over the descent.
//
// Method (no constant is fitted to this flight): at each airborne record take altitude
// (ALTI_STD_FT, pressure altitude, so the ISA pressure is right), TAS, vertical speed and
// mass; gamma = asin(vs / TAS); dV/dt by a central difference over +-5 s (1 Hz TAS is
// noisy); required thrust T = D_clean + m g sin(gamma) + m dV/dt, limited to
// [idle, max] from thrust.hpp; model fuel = sum FF(T) dt. Recorded fuel = sum 2 x
// FUEL_FLOW_KGH / 3600 dt (the column is per engine: the cruise mass loss, 0.76 kg/s,
// matches twice the column, 2 x 1390 kg/h).
//
// Segments, two ways:
//  - phases: climb from lift-off (100 ft above the departure field, TAS > 60 m/s) to the
//    first record within 300 ft of the cruise level; descent from the last such record to
//    100 ft above the arrival field;
//  - vertical rate: airborne records with VS > +300 ft/min (climb) or < -300 ft/min
//    (descent).
//
// Measured (model / recorded fuel, this build, float32 model):
//   phases:        climb 0.922 (1839 / 1996 kg), descent 0.983 (233 / 237 kg)
//   vertical rate: climb 0.919 (1744 / 1897 kg), descent 1.013 (211 / 208 kg)
// Both within the 15 % acceptance. Observations: in the climb the required thrust exceeds
// thrust.hpp's maximum (climb thrust at zero rate of climb) in about 85 % of the records
// (median 1.15 x the maximum), so the clipped model burns ~8 % less than recorded;
// unclipped it would burn ~3 % more. In the descent the required thrust is below idle in
// ~90 % of the records, so the descent figure mostly checks the idle fuel flow. The
// vertical-rate split is sensitive to its threshold in the descent (+-1000 ft/min gives
// about 1.20, since it keeps mostly the steep idle part; the climb stays at 0.91) while the
// phase split is not (dV/dt windows of +-1 to +-20 s move the phases by under 0.07).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "adapters/performance/openap_loader.hpp"
#include "core/drag.hpp"
#include "core/fuel_flow.hpp"
#include "core/thrust.hpp"
#include "fuel_validation_data.hpp"
#include "openap_test_data.hpp"

namespace tma::performance {
namespace {

using traffic::MeasuredRecord;
using Record = MeasuredRecord;
using testing::FlightPhases;

struct Burn {
  double model_kg = 0;
  double recorded_kg = 0;
  int records = 0;
  int above_max = 0;
  int below_idle = 0;
  double ratio() const { return model_kg / recorded_kg; }
};

/// Model and recorded fuel over the records i in [begin, end) that `use(i)` accepts.
template <class Use>
Burn integrate(const PerformanceParams& p, const std::vector<Record>& q, std::size_t begin, std::size_t end,
               Use use) {
  constexpr std::size_t kHalfWindow = 5;  // records (s) each side for dV/dt
  Burn b;
  for (std::size_t i = begin; i < end && i + 1 < q.size(); ++i) {
    const double dt = q[i + 1].time_s - q[i].time_s;
    if (dt <= 0 || dt > 5 || !use(i)) continue;  // skip gaps
    const std::size_t lo = i >= kHalfWindow ? i - kHalfWindow : 0;
    const std::size_t hi = std::min(q.size() - 1, i + kHalfWindow);
    const double dvdt = (q[hi].tas_mps - q[lo].tas_mps) / (q[hi].time_s - q[lo].time_s);
    const Record& r = q[i];
    const real v = static_cast<real>(r.tas_mps);
    const real h = static_cast<real>(r.pressure_altitude_m);
    const real m = static_cast<real>(r.mass_kg);
    const real gamma = std::asin(std::clamp(static_cast<real>(r.vertical_rate_mps) / v, -1.0f, 1.0f));
    const real required = drag_n(p, AeroConfig::Clean, m, v, h, gamma, 0.0f) + m * kG0 * std::sin(gamma) +
                          m * static_cast<real>(dvdt);
    const ThrustLimits lim = thrust_limits(p, v, h);
    b.above_max += required > lim.max_n;
    b.below_idle += required < lim.idle_n;
    const real thrust = std::clamp(required, lim.idle_n, lim.max_n);
    b.model_kg += static_cast<double>(fuel_flow_kgps(p, thrust)) * dt;
    b.recorded_kg += r.fuel_flow_kgps * dt;
    ++b.records;
  }
  return b;
}

void report(const char* what, const Burn& b) {
  std::printf("%-24s model %7.1f kg  recorded %7.1f kg  ratio %.3f  (%d records, %d above max, %d below idle)\n",
              what, b.model_kg, b.recorded_kg, b.ratio(), b.records, b.above_max, b.below_idle);
}

class PerformanceFuelValidation : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    qar_ = new std::vector<Record>(testing::load_qar().records);
    PerformanceCatalog c(testing::openap_dir());
    a320_ = new PerformanceParams(*c.find("A320"));
  }
  static void TearDownTestSuite() {
    delete qar_;
    delete a320_;
  }
  static std::vector<Record>* qar_;
  static PerformanceParams* a320_;
};
std::vector<Record>* PerformanceFuelValidation::qar_ = nullptr;
PerformanceParams* PerformanceFuelValidation::a320_ = nullptr;

constexpr double kAcceptance = 0.15;
constexpr double kVerticalRateMps = 300 * testing::kFtToMetres / 60;

TEST_F(PerformanceFuelValidation, ClimbAndDescentPhasesWithin15Percent) {
  const std::vector<Record>& q = *qar_;
  ASSERT_GT(q.size(), 7000u);
  const FlightPhases ph = testing::find_phases(q);
  ASSERT_TRUE(ph.valid());
  const std::size_t lift_off = ph.lift_off, toc = ph.top_of_climb, tod = ph.top_of_descent, touch_down = ph.touch_down;
  std::printf("lift-off %.0f s, top of climb %.0f s (%.0f ft), top of descent %.0f s, touch-down %.0f s\n",
              q[lift_off].time_s, q[toc].time_s, q[toc].pressure_altitude_m / testing::kFtToMetres, q[tod].time_s,
              q[touch_down].time_s);

  auto all = [](std::size_t) { return true; };
  const Burn climb = integrate(*a320_, q, lift_off, toc, all);
  const Burn descent = integrate(*a320_, q, tod, touch_down, all);
  report("climb (phase)", climb);
  report("descent (phase)", descent);
  EXPECT_GT(climb.recorded_kg, 1000);  // a sane segment: ~25 min of climb
  EXPECT_GT(descent.recorded_kg, 100);
  EXPECT_NEAR(climb.ratio(), 1.0, kAcceptance);
  EXPECT_NEAR(descent.ratio(), 1.0, kAcceptance);
}

TEST_F(PerformanceFuelValidation, ClimbAndDescentByVerticalRateWithin15Percent) {
  const std::vector<Record>& q = *qar_;
  const double field_m = testing::find_phases(q).field_m;
  auto airborne = [&](std::size_t i) {
    return q[i].pressure_altitude_m > field_m + testing::kAirborneAboveFieldFt * testing::kFtToMetres &&
           q[i].tas_mps > testing::kAirborneTasMps;
  };
  const Burn climb = integrate(*a320_, q, 0, q.size(),
                               [&](std::size_t i) { return airborne(i) && q[i].vertical_rate_mps > kVerticalRateMps; });
  const Burn descent = integrate(*a320_, q, 0, q.size(),
                                 [&](std::size_t i) { return airborne(i) && q[i].vertical_rate_mps < -kVerticalRateMps; });
  report("climb (vs > +300)", climb);
  report("descent (vs < -300)", descent);
  EXPECT_NEAR(climb.ratio(), 1.0, kAcceptance);
  EXPECT_NEAR(descent.ratio(), 1.0, kAcceptance);
}

} // namespace
} // namespace tma::performance
