#include "fuel_estimate_1.hpp"

#include "angles.hpp"
#include "fuel_step.hpp"
#include "inverse_dynamics.hpp"

namespace tma {

FuelEstimate fuel_estimate_1(const PerformanceParams& p, const std::vector<RecordedSample>& track,
                             real start_mass_kg, const FuelEstimateSettings& settings) {
  FuelEstimate out;
  out.final_mass_kg = start_mass_kg;
  real mass = start_mass_kg;
  for (std::size_t k = 0; k + 1 < track.size(); ++k) {
    const RecordedSample& a = track[k];
    const RecordedSample& b = track[k + 1];
    const double dt_s = b.time_s - a.time_s;
    if (!usable_step(a.state, b.state, dt_s, a.state.tas_mps, settings)) {
      ++out.rejected_steps;
      continue;
    }
    const real dt = static_cast<real>(dt_s);
    AircraftState s = a.state;
    s.mass_kg = mass;
    SolvedStep solved;
    solved.climb_rad = climb_for_height_change_rad(b.state.z_m - s.z_m, s.tas_mps, dt);
    solved.bank_rad = bank_for_heading_change_rad(wrap_pi(b.state.chi_rad - s.chi_rad), s.tas_mps, solved.climb_rad, dt);
    solved.wind = wind_for_position_change(b.state.x_m - s.x_m, b.state.y_m - s.y_m, s.tas_mps, s.chi_rad,
                                           solved.climb_rad, dt);
    solved.required_thrust_n =
        thrust_for_speed_change_n(p, a.config, s, b.state.tas_mps, solved.climb_rad, solved.bank_rad, dt);
    out.steps.push_back(fly_solved_step(p, a.config, s, solved, a.time_s, dt_s, settings, out));
    mass = out.steps.back().mass_kg;
  }
  return out;
}

} // namespace tma
