#pragma once
/// @file closed_loop.hpp
/// @brief Controller and plant in one process (tma-sim): the plant flies the same dynamics
/// as the prediction model with its own wind realisation, applies each first control and
/// records outcomes, fuel and separation.
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "airport.hpp"
#include "mpc_controller.hpp"
#include "scenario.hpp"
#include "wind_settings.hpp"

namespace tma {

enum class Outcome : int { NotEntered = 0, Flying = 1, Landed = 2, Exited = 3, Failed = 4 };
const char* outcome_name(Outcome o);

struct AircraftResult {
  std::string id;
  std::string type;
  Role role = Role::Arrival;
  Outcome outcome = Outcome::NotEntered;
  std::string failure;            ///< why, when failed
  int entry_step = 0;
  int finish_step = -1;
  double fuel_kg = 0;
  double time_in_tma_s = 0;
  /// Smallest horizontal distance to another flying aircraft while vertically closer than
  /// the vertical minimum (the binding separation); infinity if never that close in height.
  double min_separation_m = std::numeric_limits<double>::infinity();
  double min_distance_m = std::numeric_limits<double>::infinity();  ///< 3-D, to any other
  int separation_losses = 0;      ///< plant steps with a loss involving this aircraft
  int envelope_violations = 0;    ///< plant steps outside the unary envelope
  double final_bearing_error_deg = 0;  ///< departures: at exit, vs desired bearing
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

struct PlantSettings {
  WindSettings wind;          ///< the truth realisation's model
  std::uint64_t seed = 2;     ///< plant disturbance seed
};

/// Runs the scenario to completion (every aircraft landed, exited or failed) or max_steps.
/// `on_step` (optional) sees each update's log line as it happens.
SimResult run_closed_loop(const Airport& airport, const Scenario& scenario, MpcController& controller,
                          const std::vector<PerformanceParams>& perf_table, const PlantSettings& plant,
                          const std::function<void(const StepLog&)>& on_step = {});

} // namespace tma
