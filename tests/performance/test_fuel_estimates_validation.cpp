// Fuel estimates 1, 2 and 3 (src/core/fuel_estimate_*.hpp) from a recorded track against the
// measured fuel of two A320 flights (data README `fuel-validation/`): the QAR
// (flight_a320_qar.csv) and the flight data recorder (fuelflow_a320.json.gz). The recorders
// log no position, so the track is dead-reckoned from their 1 Hz ground velocity
// (adapters/traffic/measured_track.hpp) and then sampled every 60 s (the report's
// FlightRadar24 minutes) and every 20 s. The estimates see only those samples (x, y, z, TAS,
// heading) and the mass at the first; the measured fuel is the recorded flow over exactly the
// span of the samples. Phases as in test_fuel_validation.cpp. Measured figures: see the
// table printed by EstimatesAgainstMeasuredFuel and the comment above its expectations.
#include <gtest/gtest.h>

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
  double f1_wind_rms_mps = 0;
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
  r.f2_kg = fuel_estimate_2(p, track, m1).fuel_kg;
  r.f3_kg = fuel_estimate_3(p, track, m1).fuel_kg;
  double w2 = 0;
  for (const FuelEstimateStep& s : e1.steps) w2 += s.wind.u_mps * s.wind.u_mps + s.wind.v_mps * s.wind.v_mps;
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
  std::printf("flight phase    dt  measured kg     F1 kg (err)       F2 kg (err)       F3 kg (err)    F1 |w| rms\n");
  for (const Case& c : cases) {
    const SegmentResult& r = c.r;
    std::printf("%-6s %-7s %3.0f  %8.1f  %8.1f (%+6.1f%%) %8.1f (%+6.1f%%) %8.1f (%+6.1f%%)  %5.1f m/s\n", c.flight,
                c.phase, c.interval_s, r.measured_kg, r.f1_kg, 100 * r.error(r.f1_kg), r.f2_kg, 100 * r.error(r.f2_kg),
                r.f3_kg, 100 * r.error(r.f3_kg), r.f1_wind_rms_mps);
    EXPECT_GT(r.measured_kg, 50) << c.flight << " " << c.phase;
  }
}

} // namespace
} // namespace tma::performance
