#include "fuel_estimate_1.hpp"

#include "angles.hpp"
#include "fuel_step.hpp"
#include "inverse_dynamics.hpp"

namespace tma {

FuelEstimate fuel_estimate_1(const PerformanceParams& p, const std::vector<RecordedSample>& track,
                             real start_mass_kg, const FuelEstimateSettings& settings) {
  return estimate_step_by_step(p, track, start_mass_kg, settings,
                               [&](const RecordedSample& a, const RecordedSample& b, real dt, AircraftState& s) {
                                 SolvedStep solved;
                                 solved.climb_rad = climb_for_height_change_rad(b.state.z_m - s.z_m, s.tas_mps, dt);
                                 solved.bank_rad = bank_for_heading_change_rad(wrap_pi(b.state.chi_rad - s.chi_rad),
                                                                               s.tas_mps, solved.climb_rad, dt);
                                 solved.wind = wind_for_position_change(b.state.x_m - s.x_m, b.state.y_m - s.y_m,
                                                                        s.tas_mps, s.chi_rad, solved.climb_rad, dt);
                                 solved.required_thrust_n = thrust_for_speed_change_n(
                                     p, a.config, s, b.state.tas_mps, solved.climb_rad, solved.bank_rad, dt);
                                 return solved;
                               });
}

} // namespace tma
