#include "entry_states.hpp"

#include <algorithm>
#include <cmath>

#include "angles.hpp"
#include "flow_field.hpp"

namespace tma {

real arrival_mass_kg(const PerformanceParams& p) {
  return p.mtow_kg - 0.8f * p.fuel_capacity_l * 0.8f;
}

AircraftState arrival_entry_state(const Airport& airport, const ModelSettings& model,
                                  const PerformanceParams& perf, real bearing_compass_deg) {
  const RunwayFrame f = airport.runway(airport.arrival_runway).frame();
  const real theta = (90.0f - bearing_compass_deg) * kDegToRad;  // position angle, CCW from east
  AircraftState s;
  s.x_m = airport.tma_radius_m * std::cos(theta);
  s.y_m = airport.tma_radius_m * std::sin(theta);
  const real s_to_go = flow_distance_to_go_m(to_runway_frame(f, s.x_m, s.y_m), model.flow.max_radius_m);
  s.z_m = std::clamp(std::tan(model.landing.glide_rad) * s_to_go, 1000.0f, 4000.0f);
  s.tas_mps = 128.6f;
  s.chi_rad = flow_heading(f, model.flow.max_radius_m, s.x_m, s.y_m);
  s.mass_kg = arrival_mass_kg(perf);
  return s;
}

AircraftState departure_entry_state(const Airport& airport, const PerformanceParams& perf) {
  const Runway& r = airport.runway(airport.departure_runway);
  AircraftState s;
  s.x_m = r.threshold_x_m + r.length_m * std::cos(r.landing_chi_rad);
  s.y_m = r.threshold_y_m + r.length_m * std::sin(r.landing_chi_rad);
  s.z_m = 400.0f;
  s.tas_mps = 95.0f;
  s.chi_rad = r.landing_chi_rad;
  s.mass_kg = perf.mtow_kg;
  return s;
}

} // namespace tma
