#pragma once
/// @file recorded_sample.hpp
/// @brief One sample of a recorded flight as the fuel estimates see it: the report's known
/// values x, y, z, v_s, chi at a time (report "Fuel Estimate 1": "the following values are
/// known from the data").
#include "aircraft_state.hpp"
#include "drag.hpp"

namespace tma {

struct RecordedSample {
  double time_s = 0;  ///< any epoch; only differences are used
  /// Position, height, true airspeed and air heading (SPEC C1, C2). mass_kg is not read: the
  /// estimates carry their own mass from m(1).
  AircraftState state;
  /// Drag configuration flown from this sample on; the caller decides (aero_config_for with
  /// its runway, or Clean for a whole flight).
  AeroConfig config = AeroConfig::Clean;
};

} // namespace tma
