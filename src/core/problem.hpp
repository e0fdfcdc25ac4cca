#pragma once
/// @file problem.hpp
/// @brief One MPC update's optimisation problem in plain, device-friendly form.
#include <cstdint>

#include "aircraft_state.hpp"
#include "approach_profile_params.hpp"
#include "model_settings.hpp"
#include "performance_params.hpp"
#include "runway_frame.hpp"
#include "wind_model.hpp"

namespace tma {

/// An aircraft as the optimiser sees it for one update.
struct AircraftTask {
  AircraftState initial;
  Role role = Role::Arrival;
  int perf_index = 0;             ///< into ProblemView::perf
  real desired_bearing_rad = 0;   ///< departures: bearing from the ARP, CCW from east
  real target_alt_m = 10000.0f;   ///< departures: Z_i
  real target_tas_mps = 128.6f;   ///< departures: v_{s,D}
  real fuel_max_kg = 1.0f;        ///< F_max = H dt FF(T_max) at the current state (SPEC E3)
  real climb_reach_m = 0;         ///< dt v_max sin(gamma_max): altitude term's reach per step
  real descent_reach_m = 0;       ///< dt v_max sin(-gamma_min)
  /// The control the aircraft flies now (the first step of its previous plan), against
  /// which the smoothness term scores the plan's first step; has_previous = 0: none known.
  Control previous_control;
  int has_previous = 0;
  /// Arrivals with the reference profile (costs/approach_profile.hpp): the profile.
  ApproachProfile profile;
  /// The distance to go at the start of the horizon (the progress term's start): arrivals
  /// along the flow field, departures to their exit point (costs/departure_progress.hpp).
  real start_distance_m = 0;
  /// 1: this update the phase's climb limit is lifted (an arrival far below its profile,
  /// after a missed approach, may climb back: flight_envelope.hpp task_envelope).
  int climb_recovery = 0;
  /// Arrivals: how far this update moves the guidance's join point out (path_stretch.hpp;
  /// 0: not at all).
  real join_extension_m = 0;
  /// Departures with the fuel term net of energy (costs/departure_energy.hpp): the fuel one
  /// metre of energy height is worth at full thrust now, m g FF(T_max) / (T_max v), and the
  /// capped energy height at the start of the horizon.
  real fuel_per_energy_kg_per_m = 0;
  real start_energy_m = 0;
  /// Bit j set: the rollouts check this aircraft's separation from aircraft j
  /// (separation_partners.hpp); cull_separation_pairs clears the pairs that cannot meet
  /// inside the horizon. Every bit by default: a problem made by hand checks every pair.
  std::uint64_t separation_partners = ~std::uint64_t{0};
};

/// The guidance an arrival follows this update: the configured field, its join point moved
/// out by the task's extension.
TMA_HD inline FlowFieldSettings task_flow_field(const FlowFieldSettings& f, const AircraftTask& t) {
  FlowFieldSettings out = f;
  out.extension_m = t.join_extension_m;
  return out;
}

/// Everything a rollout reads; pointers refer to host or device arrays.
struct ProblemView {
  int n_aircraft = 0;
  const AircraftTask* tasks = nullptr;
  const PerformanceParams* perf = nullptr;
  ModelSettings model;
  RunwayFrame arrival_runway;
  WindModel wind;
  real start_time_s = 0;  ///< time of the update (s since the run's start): the nominal wind's clock
};

} // namespace tma
