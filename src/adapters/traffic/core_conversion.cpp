#include "core_conversion.hpp"

namespace tma::traffic {

AircraftState to_aircraft_state(const TrackPoint& p, double mass_kg) {
  AircraftState s;
  s.x_m = static_cast<real>(p.x_m);
  s.y_m = static_cast<real>(p.y_m);
  s.z_m = static_cast<real>(p.z_m);
  s.tas_mps = static_cast<real>(is_known(p.tas_mps) ? p.tas_mps : p.ground_speed_mps);
  s.chi_rad = static_cast<real>(is_known(p.heading_chi_rad) ? p.heading_chi_rad : p.track_chi_rad);
  s.mass_kg = static_cast<real>(mass_kg);
  return s;
}

std::vector<RecordedSample> to_recorded_samples(const Track& track) {
  std::vector<RecordedSample> out;
  out.reserve(track.points.size());
  for (const TrackPoint& p : track.points) {
    RecordedSample s;
    s.time_s = p.time_s;
    s.state = to_aircraft_state(p, 0.0);
    out.push_back(s);
  }
  return out;
}

std::optional<Role> to_core_role(TrackRole role) {
  switch (role) {
    case TrackRole::Arrival: return Role::Arrival;
    case TrackRole::Departure: return Role::Departure;
    case TrackRole::Unknown: break;
  }
  return std::nullopt;
}

} // namespace tma::traffic
