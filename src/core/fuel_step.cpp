#include "fuel_step.hpp"

#include <algorithm>
#include <cmath>

#include "dynamics.hpp"

namespace tma {

FuelEstimateStep fly_solved_step(const PerformanceParams& p, AeroConfig cfg, const AircraftState& s,
                                 const SolvedStep& solved, double time_s, double dt_s,
                                 const FuelEstimateSettings& settings, FuelEstimate& out) {
  const real dt = static_cast<real>(dt_s);
  const ThrustLimits lim = thrust_limits(p, s.tas_mps, s.z_m);
  out.above_max += solved.required_thrust_n > lim.max_n;
  out.below_idle += solved.required_thrust_n < lim.idle_n;
  real thrust = solved.required_thrust_n;
  if (settings.clip_thrust_to_limits) thrust = std::clamp(thrust, lim.idle_n, lim.max_n);
  // The throttle that gives this thrust at this state (SPEC C6), for the record: outside
  // [0, 1] when not clipped. The step flies the thrust itself, never the speed brakes, which
  // a throttle below 0 would mean to step_air.
  const real span = lim.max_n - lim.idle_n;
  const real throttle = span > 0.0f ? (thrust - lim.idle_n) / span : 0.0f;
  const Control c{throttle, solved.bank_rad, solved.climb_rad};
  const AirStep air = step_air_at_thrust(p, cfg, s, isa_air(s.z_m), thrust, 0.0f, control_trig(c), dt);
  const StepResult r = step_with_wind(s, air, solved.wind, dt);

  FuelEstimateStep step;
  step.time_s = time_s;
  step.dt_s = dt_s;
  step.control = c;
  step.required_thrust_n = solved.required_thrust_n;
  step.thrust_n = r.thrust_n;
  step.wind = solved.wind;
  // fuel_flow_kgps is positive for every thrust (its ratio is soft-clamped at 0.03), so this
  // guard only holds the report's rule should the fuel model change.
  step.fuel_kg = std::max(r.fuel_kg, 0.0f);
  step.predicted = r.next;
  step.predicted.mass_kg = s.mass_kg - step.fuel_kg;
  step.mass_kg = step.predicted.mass_kg;
  out.fuel_kg += static_cast<double>(step.fuel_kg);
  out.final_mass_kg = step.mass_kg;
  return step;
}

namespace {
bool finite_state(const AircraftState& s) {
  return std::isfinite(s.x_m) && std::isfinite(s.y_m) && std::isfinite(s.z_m) && std::isfinite(s.tas_mps) &&
         std::isfinite(s.chi_rad);
}
}  // namespace

bool usable_step(const AircraftState& a, const AircraftState& b, double dt_s, real start_tas_mps,
                 const FuelEstimateSettings& settings) {
  return finite_state(a) && finite_state(b) && dt_s > 0 && dt_s <= settings.max_gap_s &&
         start_tas_mps >= settings.min_tas_mps;
}

} // namespace tma
