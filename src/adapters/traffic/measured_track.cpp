#include "measured_track.hpp"

#include <algorithm>
#include <cmath>

namespace tma::traffic {
namespace {

double or_zero(double v) { return is_known(v) ? v : 0.0; }

}  // namespace

std::vector<RecordedSample> measured_track(const MeasuredFlight& flight, std::size_t begin, std::size_t end,
                                           double interval_s) {
  std::vector<RecordedSample> out;
  const std::vector<MeasuredRecord>& q = flight.records;
  end = std::min(end, q.size());
  if (begin >= end) return out;
  double x = 0, y = 0;
  double next_s = q[begin].time_s;
  for (std::size_t i = begin; i < end; ++i) {
    const MeasuredRecord& r = q[i];
    if (i > begin) {
      const MeasuredRecord& p = q[i - 1];
      // Trapezoid of the ground velocity between the two records.
      const double dt = r.time_s - p.time_s;
      const double chi0 = or_zero(p.track_chi_rad), chi1 = or_zero(r.track_chi_rad);
      x += 0.5 * dt * (p.ground_speed_mps * std::cos(chi0) + r.ground_speed_mps * std::cos(chi1));
      y += 0.5 * dt * (p.ground_speed_mps * std::sin(chi0) + r.ground_speed_mps * std::sin(chi1));
    }
    if (interval_s > 0 && r.time_s + 1e-6 < next_s) continue;
    RecordedSample s;
    s.time_s = r.time_s;
    s.state.x_m = static_cast<real>(x);
    s.state.y_m = static_cast<real>(y);
    s.state.z_m = static_cast<real>(r.pressure_altitude_m);
    s.state.tas_mps = static_cast<real>(r.tas_mps);
    s.state.chi_rad = static_cast<real>(or_zero(is_known(r.heading_chi_rad) ? r.heading_chi_rad : r.track_chi_rad));
    s.state.mass_kg = static_cast<real>(r.mass_kg);
    out.push_back(s);
    if (interval_s > 0) {
      while (next_s <= r.time_s + 1e-6) next_s += interval_s;
    }
  }
  return out;
}

double measured_fuel_kg(const MeasuredFlight& flight, double from_s, double to_s) {
  const std::vector<MeasuredRecord>& q = flight.records;
  double kg = 0;
  for (std::size_t i = 0; i + 1 < q.size(); ++i) {
    if (q[i].time_s < from_s || q[i].time_s >= to_s) continue;
    kg += q[i].fuel_flow_kgps * (q[i + 1].time_s - q[i].time_s);
  }
  return kg;
}

} // namespace tma::traffic
