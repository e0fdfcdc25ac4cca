#pragma once
/// @file plant_result.hpp
/// @brief What a plant run records: per-aircraft outcomes, fuel and separation, the
/// trajectory log and the per-update log lines. Shared by tma-sim (closed_loop.hpp) and
/// tma-plant, which fly the same Plant.
#include <limits>
#include <string>
#include <vector>

#include "aircraft_state.hpp"
#include "reference_flight.hpp"

namespace tma {

enum class Outcome : int { NotEntered = 0, Flying = 1, Landed = 2, Exited = 3, Failed = 4 };
const char* outcome_name(Outcome o);

struct AircraftResult {
  std::string id;
  std::string type;
  Role role = Role::Arrival;
  Outcome outcome = Outcome::NotEntered;
  std::string failure;            ///< why, when failed
  int entry_step = 0;             ///< when it began flying (a held departure: its release)
  int release_delay_steps = 0;    ///< departures: steps held for traffic past the scheduled entry
  int finish_step = -1;
  double fuel_kg = 0;
  double fuel_remaining_kg = 0;   ///< mass above OEW (the model's fuel on board) at the last step flown
  double time_in_tma_s = 0;
  /// Smallest horizontal distance to another flying aircraft while vertically closer than
  /// the vertical minimum (the binding separation); infinity if never that close in height.
  double min_separation_m = std::numeric_limits<double>::infinity();
  double min_distance_m = std::numeric_limits<double>::infinity();  ///< 3-D, to any other
  int separation_losses = 0;      ///< plant steps with a loss involving this aircraft
  int envelope_violations = 0;    ///< plant steps outside the unary envelope
  double final_bearing_error_deg = 0;  ///< departures: at exit, vs desired bearing
  ReferenceFlight reference;           ///< the same entry flown ideally (reference_flight.hpp)
};

/// One row of the trajectory log.
struct TrajectoryRow {
  int step;
  double time_s;
  std::string id;
  AircraftState state;
  Control control;
  bool infeasible_plan;
};

/// One update's line of the run summary.
struct StepLog {
  int step;
  int active;
  int iterations;
  double solve_ms;
  int infeasible;
  int separation_losses;
};

struct SimResult {
  std::vector<AircraftResult> aircraft;
  std::vector<TrajectoryRow> trajectory;
  std::vector<StepLog> steps;
  int steps_run = 0;
  int separation_losses = 0;  ///< pairs x steps in the plant
  double total_fuel_kg = 0;
  int landed = 0, exited = 0, failed = 0;
  double max_solve_ms = 0;
  double mean_solve_ms = 0;
};

} // namespace tma
