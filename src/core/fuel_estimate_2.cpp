#include "fuel_estimate_2.hpp"

#include <algorithm>
#include <cmath>

#include "angles.hpp"
#include "fuel_step.hpp"
#include "inverse_dynamics.hpp"

namespace tma {

FuelEstimate fuel_estimate_2(const PerformanceParams& p, const std::vector<RecordedSample>& track,
                             real start_mass_kg, const FuelEstimateSettings& settings) {
  return estimate_step_by_step(
      p, track, start_mass_kg, settings,
      [&](const RecordedSample& a, const RecordedSample& b, real dt, AircraftState& s) {
        const real dx = b.state.x_m - a.state.x_m, dy = b.state.y_m - a.state.y_m, dz = b.state.z_m - a.state.z_m;
        // Dead reckoning of the distance flown (report eq. FE2 d and v^), floored at 1 m/s as
        // step_air floors the speed it divides by (a sample repeated at the same position).
        const real tas_hat = std::max(std::sqrt(dx * dx + dy * dy + dz * dz) / dt, 1.0f);
        s.tas_mps = tas_hat;
        SolvedStep solved;
        solved.climb_rad = climb_for_height_change_rad(dz, tas_hat, dt);
        const real track_rad = std::atan2(dy, dx);  // chi^ (report eq. FE2), on the circle
        solved.bank_rad =
            bank_for_heading_change_rad(wrap_pi(track_rad - a.state.chi_rad), tas_hat, solved.climb_rad, dt);
        solved.wind = Wind{};  // the estimate assumes still air
        solved.required_thrust_n =
            thrust_for_speed_change_n(p, a.config, s, b.state.tas_mps, solved.climb_rad, solved.bank_rad, dt);
        return solved;
      });
}

} // namespace tma
