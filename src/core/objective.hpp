#pragma once
/// @file objective.hpp
/// @brief The small stack that combines the cost terms (STYLE 4): horizon means of the
/// per-step terms (SPEC E2) weighted by the report's alphas into J_T in [0, 1].
#include "hd.hpp"
#include "model_settings.hpp"

namespace tma {

/// Per-term values of one aircraft's plan, each in [0, 1] (1 best). Departures use
/// bearing, fuel, altitude, speed; arrivals use heading, descent, fuel.
struct CostBreakdown {
  real bearing = 0;
  real fuel = 0;
  real altitude = 0;
  real speed = 0;
  real heading = 0;
  real descent = 0;
  real progress = 0;    ///< cost-to-go: arrivals costs/approach_profile.hpp, departures costs/departure_progress.hpp
  real smoothness = 0;  ///< control changes (costs/smoothness.hpp)
  real total = 0;
};

/// Running sums of the per-step terms over the horizon.
struct TermSums {
  real a = 0;  ///< departure bearing | arrival heading
  real b = 0;  ///< departure altitude | arrival descent angle
  real c = 0;  ///< departure speed | arrival approach speed
  real smooth = 0;  ///< smoothness, both roles
  /// Distance to go after the last predicted step (the progress term's end): arrivals
  /// along the flow field, negative once the plan has entered the landing envelope;
  /// departures to the exit point, negative once the plan has left the TMA.
  real last_distance_m = 0;
  real burn_kg = 0;
  /// Departures with the fuel term net of energy (costs/departure_energy.hpp): the capped
  /// energy height after the last predicted step flown (0: none yet).
  real end_energy_m = 0;
};

/// J^D_T = sum alpha_j J^D_j, with the per-step terms averaged over the H predicted steps
/// (plus the optional progress and smoothness terms).
TMA_HD inline CostBreakdown departure_objective(const DepartureWeights& w, const TermSums& s,
                                                int horizon, real fuel_term, real progress_term) {
  const real inv_h = 1.0f / static_cast<real>(horizon);
  CostBreakdown c;
  c.bearing = s.a * inv_h;
  c.altitude = s.b * inv_h;
  c.speed = s.c * inv_h;
  c.fuel = fuel_term;
  c.progress = progress_term;
  c.smoothness = s.smooth * inv_h;
  c.total = w.bearing * c.bearing + w.fuel * c.fuel + w.altitude * c.altitude + w.speed * c.speed +
            w.progress * c.progress + w.smoothness * c.smoothness;
  return c;
}

/// J^A_T = sum alpha~_j J^A_j (SPEC E7 weights, plus the optional approach-speed,
/// progress and smoothness terms).
TMA_HD inline CostBreakdown arrival_objective(const ArrivalWeights& w, const TermSums& s,
                                              int horizon, real fuel_term, real progress_term) {
  const real inv_h = 1.0f / static_cast<real>(horizon);
  CostBreakdown c;
  c.heading = s.a * inv_h;
  c.descent = s.b * inv_h;
  c.speed = s.c * inv_h;
  c.fuel = fuel_term;
  c.progress = progress_term;
  c.smoothness = s.smooth * inv_h;
  c.total = w.heading * c.heading + w.descent * c.descent + w.fuel * c.fuel + w.speed * c.speed +
            w.progress * c.progress + w.smoothness * c.smoothness;
  return c;
}

} // namespace tma
