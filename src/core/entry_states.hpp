#pragma once
/// @file entry_states.hpp
/// @brief Where and how aircraft enter the problem (SPEC defaults "departure start" and
/// "arrival start", report section "Trajectory Planning").
#include "aircraft_state.hpp"
#include "airport.hpp"
#include "model_settings.hpp"
#include "performance_params.hpp"

namespace tma {

/// Arrival mass: MTOW less 80 % of the fuel capacity at 0.8 kg/L (report's assumption).
real arrival_mass_kg(const PerformanceParams& p);

/// An arrival on the TMA boundary at a compass bearing from the ARP: height tan(beta_f) s
/// (s along the flow arc) clipped to 1,000-4,000 m, 250 kt, heading along the flow field.
AircraftState arrival_entry_state(const Airport& airport, const ModelSettings& model,
                                  const PerformanceParams& perf, real bearing_compass_deg);

/// A departure 400 m above the field over the far end of its runway, on the runway
/// heading, at 95 m/s and MTOW.
AircraftState departure_entry_state(const Airport& airport, const PerformanceParams& perf);

} // namespace tma
