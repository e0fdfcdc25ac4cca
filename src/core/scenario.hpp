#pragma once
/// @file scenario.hpp
/// @brief A traffic scenario for the closed-loop simulator: who enters when, where, with
/// which targets.
#include <string>
#include <vector>

#include "aircraft_state.hpp"

namespace tma {

struct ScenarioAircraft {
  std::string id;
  std::string type = "A320";   ///< ICAO type as given
  Role role = Role::Arrival;
  int perf_index = 0;          ///< into the simulator's performance table
  int entry_step = 0;          ///< MPC step at which it becomes active
  AircraftState initial;       ///< state at entry
  real desired_bearing_rad = 0;  ///< departures, CCW from east
  real target_alt_m = 10000.0f;
  real target_tas_mps = 128.6f;
  bool emergency = false;  ///< declared: first in the landing sequence
};

struct Scenario {
  std::string name;
  std::vector<ScenarioAircraft> aircraft;
  int max_steps = 200;  ///< the run ends here even if aircraft are still flying
};

} // namespace tma
