#pragma once
/// @file flight_quality.hpp
/// @brief Measures of how flyable a flown trajectory is (issue 15's acceptance measures):
/// total turning (a loop is 360 deg of it), height gained after an arrival's descent began,
/// height lost by a departure before it exits, and how often the commanded climb angle
/// holds within 1 deg from one step to the next. Pure functions of the plant's log, so
/// tma-sim reports them and the tests check them on hand-made tracks.
#include <string>
#include <vector>

#include "plant_result.hpp"

namespace tma {

struct FlightQuality {
  double total_turn_deg = 0;       ///< sum of |heading change| over the flight
  /// Arrivals: sum of the positive height steps after the first step that lost more than
  /// `kDescentStartM`; departures: sum of the negative height steps (as a positive number).
  double height_reversal_m = 0;
  /// Share of consecutive step pairs whose commanded climb angle differs by at most 1 deg.
  double steady_climb_fraction = 1;
  int steps = 0;                   ///< plant steps flown
};

/// Height loss in one step that marks the start of an arrival's descent (ignores noise).
constexpr double kDescentStartM = 5.0;
/// Largest change of the commanded climb angle between steps that counts as steady.
constexpr double kSteadyClimbChangeDeg = 1.0;

/// The measures of one aircraft from its rows of the trajectory log, in step order.
FlightQuality flight_quality(Role role, const std::vector<TrajectoryRow>& rows);

/// The rows of one aircraft from a whole run's log, in step order.
std::vector<TrajectoryRow> rows_of(const std::vector<TrajectoryRow>& log, const std::string& id);

} // namespace tma
