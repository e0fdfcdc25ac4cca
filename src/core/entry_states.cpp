#include "entry_states.hpp"

#include <algorithm>
#include <cmath>

#include "angles.hpp"
#include "costs/approach_profile.hpp"
#include "flow_field.hpp"
#include "smc_problem.hpp"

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
  const real s_to_go = flow_distance_to_go_m(to_runway_frame(f, s.x_m, s.y_m), model.flow);
  s.tas_mps = 128.6f;
  s.mass_kg = arrival_mass_kg(perf);
  // SPEC's arrival start is on the glide path from anywhere, tan(beta_f) s. With the
  // reference profile on, the start is on the profile instead (its level segment lies
  // below the glide path): an airliner that enters on the glide path at 250 kt has more
  // energy than idle drag can take off before the gate on the shortest path, and must
  // stretch it (issue 15; SPEC "Plans a pilot could fly" allows the change).
  const real start = model.profile.enabled ? profile_height_m(approach_profile_for(perf, model, s), s_to_go)
                                           : std::tan(model.landing.glide_rad) * s_to_go;
  // SPEC clips to 1,000-4,000 m; the profile needs no floor (it never falls below the
  // gate height outside the gate), and the floor would start a straight-in arrival above
  // it (658 m at 28.5 km for an A320 at 250 kt in the report's TMA).
  s.z_m = std::clamp(start, model.profile.enabled ? 0.0f : 1000.0f, 4000.0f);
  s.chi_rad = flow_heading(f, model.flow, s.x_m, s.y_m);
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
