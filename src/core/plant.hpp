#pragma once
/// @file plant.hpp
/// @brief The simulated traffic: a scenario's aircraft flying the prediction model's
/// dynamics with their own wind realisation (the truth). Aircraft enter at their entry
/// step, fly the control they are given each step, and finish when they land, leave the
/// TMA or fail; the plant records outcomes, fuel, the trajectory and separation.
///
/// tma-sim drives it with an MpcController in the same process (closed_loop.cpp);
/// tma-plant drives it with the advisories it receives over DDS. Both call the same
/// begin_step / active / advance sequence, so the same controls give the same bits.
#include <cstdint>
#include <vector>

#include "airport.hpp"
#include "mpc_controller.hpp"
#include "plant_result.hpp"
#include "scenario.hpp"
#include "wind_settings.hpp"
#include "wind_truth.hpp"

namespace tma {

struct PlantSettings {
  WindSettings wind;          ///< the truth realisation's model
  std::uint64_t seed = 2;     ///< plant disturbance seed
};

/// The control an aircraft flies for one step, and whether it came from an infeasible plan
/// (recorded in the trajectory log).
struct AppliedControl {
  Control control;
  bool infeasible_plan = false;
};

/// Hold heading, altitude and speed, approximately: mid throttle, wings level, level flight.
/// What the plant flies when it has no plan for an aircraft.
inline Control plant_hold_control() { return Control{0.5f, 0.0f, 0.0f}; }

class Plant {
 public:
  /// `perf_table` is indexed by ScenarioAircraft::perf_index.
  Plant(const Airport& airport, Scenario scenario, const ModelSettings& model,
        std::vector<PerformanceParams> perf_table, const PlantSettings& settings);

  /// Starts step `step` (0, 1, 2, ... in order): the aircraft whose entry step has come begin
  /// flying at their initial state; a departure whose start is not clear of the traffic in
  /// the air is held (released at the first clear step, the delay recorded). Returns false when nothing flies and nothing is left to
  /// enter: the run is over.
  bool begin_step(int step);

  /// Scenario indices of the aircraft flying in the current step, in scenario order.
  const std::vector<std::size_t>& flying() const { return flying_; }

  /// The controller's input for the flying aircraft, in the order of flying().
  std::vector<ActiveAircraft> active() const;

  /// Flies each aircraft of flying() one step dt with controls[f] (f indexes flying()) in the
  /// truth wind; records the trajectory, outcomes and separation. Returns the separation
  /// losses (pairs) of the step.
  int advance(const std::vector<AppliedControl>& controls);

  /// Ends the run after `steps_run` steps: aircraft still flying fail, totals are summed.
  /// The per-update log and solve times are the driver's to fill.
  SimResult finish(int steps_run);

  const Scenario& scenario() const { return scenario_; }
  const AircraftState& state(std::size_t i) const { return state_[i]; }
  const AircraftResult& result(std::size_t i) const { return res_.aircraft[i]; }
  int step() const { return step_; }

 private:
  void finish_if_done(std::size_t i);
  bool clear_for_departure(std::size_t i) const;
  int record_separation();

  Scenario scenario_;
  ModelSettings model_;
  std::vector<PerformanceParams> perf_;
  RunwayFrame arrival_rwy_;
  WindTruth wind_truth_;  ///< one realisation evolving over the whole run, shared by every aircraft
  std::vector<AircraftState> state_;
  std::vector<std::size_t> flying_;
  SimResult res_;
  int step_ = -1;
};

} // namespace tma
