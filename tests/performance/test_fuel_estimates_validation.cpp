// Fuel estimates 1, 2 and 3 (src/core/fuel_estimate_*.hpp) from a recorded track against the
// measured fuel of two A320 flights (data README `fuel-validation/`): the QAR
// (flight_a320_qar.csv) and the flight data recorder (fuelflow_a320.json.gz). The recorders
// log no position, so the track is dead-reckoned from their 1 Hz ground velocity
// (adapters/traffic/measured_track.hpp) and then sampled every 60 s (the report's
// FlightRadar24 minutes) and every 20 s. The estimates see only those samples (x, y, z, TAS,
// heading) and the mass at the first; the measured fuel is the recorded flow over exactly the
// span of the samples. Phases as in test_fuel_validation.cpp (fuel_validation_data.hpp).
//
// Measured (estimate / measured - 1; this build, float32 model, thrust clipped to the
// model's limits, SPEC C6):
//            climb 60 s   descent 60 s   climb 20 s   descent 20 s
//   QAR  F1    -5.9 %        -2.7 %        -7.4 %        -2.7 %
//        F2   -12.3 %        +4.3 %       -30.8 %        -0.6 %
//        F3    -7.5 %        -0.3 %        -7.8 %        -1.4 %
//   FDR  F1    -1.4 %        -4.0 %        -2.7 %        -4.1 %
//        F2   -10.3 %        -2.3 %       -31.7 %        -9.8 %
//        F3    -2.8 %        -2.6 %        -3.1 %        -3.3 %
// All within the 15 % at 60 s, also with the 60 s grid started 15, 30 or 45 s later.
// Observations:
//  - Estimate 2 fails at 20 s in the climbs. It takes the ground speed for the airspeed, so a
//    tailwind w adds m (v - v^) / dt ~ -m w / dt to every step's thrust: not a telescoping
//    sum like estimate 1's m dv, but a bias that grows as dt shrinks. Both climbs had a
//    tailwind (estimate 1's mean along-heading wind +9 m/s QAR, +5 m/s FDR): -31 % at 20 s,
//    -10 to -12 % at 60 s. A headwind would bias it upwards the same way. Its other known
//    weakness, circling inside one interval, is in tests/core (Estimate2OverestimatesACircle).
//  - Estimates 1 and 3 are low in the climbs because the required thrust exceeds the model's
//    maximum (climb thrust at zero rate of climb) in 75-90 % of the steps, as the 1 Hz model
//    validation found; unclipped, estimate 1 is +3 %. In the descents the required thrust is
//    below idle almost everywhere; the report's reading without the idle floor (the burn
//    only kept >= 0) gives -24 to -26 %, so clipping to idle is what makes the descents right.
//  - Estimate 3 smoothed (half-window two intervals) moves by under 5 points.
//  - The QAR has no track or heading: it is laid along +x, so its wind is the along-track
//    wind only, and estimate 2's bank is zero.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "adapters/performance/openap_loader.hpp"
#include "adapters/traffic/measured_track.hpp"
#include "core/fuel_estimate_1.hpp"
#include "core/fuel_estimate_2.hpp"
#include "core/fuel_estimate_3.hpp"
#include "fuel_validation_data.hpp"
#include "openap_test_data.hpp"

namespace tma::performance {
namespace {

struct SegmentResult {
  double measured_kg = 0, f1_kg = 0, f2_kg = 0, f3_kg = 0;
  double f1_unclipped_kg = 0, f3_smoothed_kg = 0;
  double f1_above_max = 0, f2_above_max = 0;  ///< fractions of the steps
  double f1_wind_rms_mps = 0;
  double f1_tailwind_mps = 0;  ///< mean wind along the heading (+ from behind)
  double error(double kg) const { return kg / measured_kg - 1.0; }
};

SegmentResult estimate_segment(const PerformanceParams& p, const traffic::MeasuredFlight& f, std::size_t begin,
                               std::size_t end, double interval_s) {
  const std::vector<RecordedSample> track = traffic::measured_track(f, begin, end, interval_s);
  SegmentResult r;
  if (track.size() < 2) return r;
  r.measured_kg = traffic::measured_fuel_kg(f, track.front().time_s, track.back().time_s);
  const real m1 = track.front().state.mass_kg;
  const FuelEstimate e1 = fuel_estimate_1(p, track, m1);
  r.f1_kg = e1.fuel_kg;
  const FuelEstimate e2 = fuel_estimate_2(p, track, m1);
  r.f2_kg = e2.fuel_kg;
  r.f3_kg = fuel_estimate_3(p, track, m1).fuel_kg;
  FuelEstimateSettings unclipped;
  unclipped.clip_thrust_to_limits = false;
  r.f1_unclipped_kg = fuel_estimate_1(p, track, m1, unclipped).fuel_kg;
  FuelEstimate3Settings smoothed;
  smoothed.smoothing_half_window_s = 2 * interval_s;
  r.f3_smoothed_kg = fuel_estimate_3(p, track, m1, smoothed).fuel_kg;
  r.f1_above_max = static_cast<double>(e1.above_max) / std::max<std::size_t>(1, e1.steps.size());
  r.f2_above_max = static_cast<double>(e2.above_max) / std::max<std::size_t>(1, e2.steps.size());
  double w2 = 0;
  double tail = 0;
  for (std::size_t k = 0; k < e1.steps.size(); ++k) {
    const FuelEstimateStep& s = e1.steps[k];
    w2 += s.wind.u_mps * s.wind.u_mps + s.wind.v_mps * s.wind.v_mps;
    // Steps and samples align: the 1 Hz recorders have no gaps in these phases.
    const real chi = track[k].state.chi_rad;
    tail += s.wind.u_mps * std::cos(chi) + s.wind.v_mps * std::sin(chi);
  }
  r.f1_tailwind_mps = e1.steps.empty() ? 0 : tail / e1.steps.size();
  r.f1_wind_rms_mps = e1.steps.empty() ? 0 : std::sqrt(w2 / e1.steps.size());
  return r;
}

class FuelEstimatesValidation : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    qar_ = new traffic::MeasuredFlight(testing::load_qar());
    fdr_ = new traffic::MeasuredFlight(testing::load_fdr());
    PerformanceCatalog c(testing::openap_dir());
    a320_ = new PerformanceParams(*c.find("A320"));
  }
  static void TearDownTestSuite() {
    delete qar_;
    delete fdr_;
    delete a320_;
  }
  static traffic::MeasuredFlight* qar_;
  static traffic::MeasuredFlight* fdr_;
  static PerformanceParams* a320_;
};
traffic::MeasuredFlight* FuelEstimatesValidation::qar_ = nullptr;
traffic::MeasuredFlight* FuelEstimatesValidation::fdr_ = nullptr;
PerformanceParams* FuelEstimatesValidation::a320_ = nullptr;

constexpr double kAcceptance = 0.15;

struct Case {
  const char* flight;
  const char* phase;
  double interval_s;
  SegmentResult r;
};

TEST_F(FuelEstimatesValidation, EstimatesAgainstMeasuredFuel) {
  std::vector<Case> cases;
  for (const traffic::MeasuredFlight* f : {qar_, fdr_}) {
    const char* name = f == qar_ ? "QAR" : "FDR";
    ASSERT_GT(f->records.size(), 7000u) << name;
    const testing::FlightPhases ph = testing::find_phases(f->records);
    ASSERT_TRUE(ph.valid()) << name;
    for (double interval : {60.0, 20.0}) {
      cases.push_back({name, "climb", interval, estimate_segment(*a320_, *f, ph.lift_off, ph.top_of_climb + 1, interval)});
      cases.push_back({name, "descent", interval, estimate_segment(*a320_, *f, ph.top_of_descent, ph.touch_down + 1, interval)});
    }
  }
  std::printf("flight  phase    dt  measured   F1 err  F2 err  F3 err | F1 unclipped  F3 smoothed | >max F1 F2 | F1 |w| rms, tail\n");
  for (const Case& c : cases) {
    const SegmentResult& r = c.r;
    std::printf("%-6s  %-7s %3.0f  %7.1f kg %+6.1f%% %+6.1f%% %+6.1f%% |     %+6.1f%%      %+6.1f%% | %3.0f%% %3.0f%% | %5.1f %+5.1f m/s\n",
                c.flight, c.phase, c.interval_s, r.measured_kg, 100 * r.error(r.f1_kg), 100 * r.error(r.f2_kg),
                100 * r.error(r.f3_kg), 100 * r.error(r.f1_unclipped_kg), 100 * r.error(r.f3_smoothed_kg),
                100 * r.f1_above_max, 100 * r.f2_above_max, r.f1_wind_rms_mps, r.f1_tailwind_mps);
    EXPECT_GT(r.measured_kg, 50) << c.flight << " " << c.phase;
    // The acceptance: within 15 % at 60 s. Estimates 1 and 3 also hold it at 20 s;
    // estimate 2 does not in the climbs at 20 s (see the file comment), so at 20 s only its
    // measured error is printed.
    const std::string what = std::string(c.flight) + " " + c.phase + " " + std::to_string(int(c.interval_s)) + " s";
    EXPECT_NEAR(r.error(r.f1_kg), 0, kAcceptance) << what;
    EXPECT_NEAR(r.error(r.f3_kg), 0, kAcceptance) << what;
    if (c.interval_s >= 60) {
      EXPECT_NEAR(r.error(r.f2_kg), 0, kAcceptance) << what;
    }
  }
}

TEST_F(FuelEstimatesValidation, SixtySecondResultsHoldForEveryPhaseOfTheGrid) {
  // Where the minute samples fall must not decide the acceptance: start the 60 s grid 0, 15,
  // 30 and 45 s into each phase.
  for (const traffic::MeasuredFlight* f : {qar_, fdr_}) {
    const testing::FlightPhases ph = testing::find_phases(f->records);
    for (std::size_t offset : {0, 15, 30, 45}) {
      for (bool climb : {true, false}) {
        const SegmentResult r = climb ? estimate_segment(*a320_, *f, ph.lift_off + offset, ph.top_of_climb + 1, 60)
                                      : estimate_segment(*a320_, *f, ph.top_of_descent + offset, ph.touch_down + 1, 60);
        const std::string what = std::string(f == qar_ ? "QAR" : "FDR") + (climb ? " climb" : " descent") +
                                 " offset " + std::to_string(offset) + " s";
        EXPECT_NEAR(r.error(r.f1_kg), 0, kAcceptance) << what;
        EXPECT_NEAR(r.error(r.f2_kg), 0, kAcceptance) << what;
        EXPECT_NEAR(r.error(r.f3_kg), 0, kAcceptance) << what;
      }
    }
  }
}

} // namespace
} // namespace tma::performance
