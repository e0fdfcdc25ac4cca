#include "flight_quality.hpp"

#include <algorithm>
#include <cmath>

#include "angles.hpp"

namespace tma {

FlightQuality flight_quality(Role role, const std::vector<TrajectoryRow>& rows) {
  FlightQuality q;
  q.steps = static_cast<int>(rows.size());
  bool descending = false;
  int pairs = 0, steady = 0;
  for (std::size_t k = 1; k < rows.size(); ++k) {
    const AircraftState& a = rows[k - 1].state;
    const AircraftState& b = rows[k].state;
    const double dchi = std::fabs(static_cast<double>(wrap_pi(b.chi_rad - a.chi_rad)));
    q.total_turn_deg += dchi * 180.0 / 3.14159265358979323846;
    const double dz = static_cast<double>(b.z_m) - static_cast<double>(a.z_m);
    if (role == Role::Arrival) {
      if (descending && dz > 0) q.height_reversal_m += dz;
      if (dz < -kDescentStartM) descending = true;
    } else if (dz < 0) {
      q.height_reversal_m -= dz;
    }
    const double dgamma_deg =
        std::fabs(static_cast<double>(rows[k].control.climb_rad - rows[k - 1].control.climb_rad)) * 180.0 /
        3.14159265358979323846;
    ++pairs;
    if (dgamma_deg <= kSteadyClimbChangeDeg + 1e-4) ++steady;
  }
  q.steady_climb_fraction = pairs == 0 ? 1.0 : static_cast<double>(steady) / static_cast<double>(pairs);
  return q;
}

std::vector<TrajectoryRow> rows_of(const std::vector<TrajectoryRow>& log, const std::string& id) {
  std::vector<TrajectoryRow> out;
  for (const TrajectoryRow& r : log) {
    if (r.id == id) out.push_back(r);
  }
  std::stable_sort(out.begin(), out.end(), [](const TrajectoryRow& x, const TrajectoryRow& y) { return x.step < y.step; });
  return out;
}

} // namespace tma
