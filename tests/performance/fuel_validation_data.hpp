#pragma once
/// @file fuel_validation_data.hpp
/// @brief The measured flights of `fuel-validation/` (data README) and their climb and
/// descent phases, shared by the model's fuel validation and the fuel estimates' validation.
#include <algorithm>
#include <cstddef>
#include <string>
#include <vector>

#include "adapters/traffic/measured_flight.hpp"

namespace tma::performance::testing {

inline std::string fuel_validation_dir() { return std::string(TMA_SHARED_DATA_DIR) + "/fuel-validation"; }
inline traffic::MeasuredFlight load_qar() { return traffic::read_qar_csv(fuel_validation_dir() + "/flight_a320_qar.csv"); }
inline traffic::MeasuredFlight load_fdr() { return traffic::read_fdr_json(fuel_validation_dir() + "/fuelflow_a320.json.gz"); }

constexpr double kFtToMetres = 0.3048;
constexpr double kAirborneAboveFieldFt = 100;
constexpr double kAirborneTasMps = 60;
constexpr double kCruiseBandFt = 300;

/// Record indices of the phases: climb from lift-off (100 ft above the departure field, TAS
/// > 60 m/s) to the first record within 300 ft of the cruise level; descent from the last
/// such record to the last airborne record.
struct FlightPhases {
  std::size_t lift_off, top_of_climb, top_of_descent, touch_down;
  double field_m;
  bool valid() const { return lift_off < top_of_climb && top_of_climb < top_of_descent && top_of_descent < touch_down; }
};

inline FlightPhases find_phases(const std::vector<traffic::MeasuredRecord>& q) {
  FlightPhases ph{q.size(), q.size(), 0, 0, 0};
  if (q.empty()) return ph;
  ph.field_m = std::min(q.front().pressure_altitude_m, q.back().pressure_altitude_m);
  double top_m = 0;
  for (const auto& r : q) top_m = std::max(top_m, r.pressure_altitude_m);
  for (std::size_t i = 0; i < q.size(); ++i) {
    if (q[i].pressure_altitude_m > ph.field_m + kAirborneAboveFieldFt * kFtToMetres && q[i].tas_mps > kAirborneTasMps) {
      ph.lift_off = std::min(ph.lift_off, i);
      ph.touch_down = i;
    }
    if (q[i].pressure_altitude_m >= top_m - kCruiseBandFt * kFtToMetres) {
      ph.top_of_climb = std::min(ph.top_of_climb, i);
      ph.top_of_descent = i;
    }
  }
  return ph;
}

} // namespace tma::performance::testing
