#include "state_conversion.hpp"

#include <cmath>

#include "bounds_check.hpp"
#include "heading_conversion.hpp"
#include "real_conversion.hpp"

namespace tma::dds {


std::string check_bounds(const StateMessage& m) {
  std::string why;
  check_chars(why, "id", m.id, IdlBounds::aircraft_id_chars);
  check_chars(why, "callsign", m.callsign, IdlBounds::callsign_chars);
  check_chars(why, "icao_type", m.icao_type, IdlBounds::icao_type_chars);
  return why;
}

tma_idl::AircraftState to_idl(const StateMessage& m) {
  tma_idl::AircraftState s;
  s.id(m.id);
  s.callsign(m.callsign);
  s.icao_type(m.icao_type);
  s.role(m.role == Role::Departure ? tma_idl::ROLE_DEPARTURE : tma_idl::ROLE_ARRIVAL);
  s.time_s(m.time_s);
  s.position().lat_deg(m.lat_deg);
  s.position().lon_deg(m.lon_deg);
  s.position().altitude_m(m.altitude_msl_m);
  s.local_state().x_m(m.state.x_m);
  s.local_state().y_m(m.state.y_m);
  s.local_state().z_m(m.state.z_m);
  s.local_state().chi_rad(m.state.chi_rad);
  s.tas_mps(m.state.tas_mps);
  s.heading_deg(chi_to_compass_deg(m.state.chi_rad));
  s.vertical_rate_mps(m.vertical_rate_mps);
  s.mass_kg(m.state.mass_kg);
  const bool has_bearing = !std::isnan(m.intent.desired_bearing_rad);
  s.intent().exit_bearing_deg(has_bearing ? chi_to_compass_deg(m.intent.desired_bearing_rad) : kNaN);
  s.intent().target_altitude_m(m.intent.target_alt_m);
  s.intent().target_tas_mps(m.intent.target_tas_mps);
  s.emergency(m.emergency);
  switch (m.source) {
    case StateSource::Replay: s.source(tma_idl::SOURCE_REPLAY); break;
    case StateSource::Simulation: s.source(tma_idl::SOURCE_SIMULATION); break;
    case StateSource::Live: s.source(tma_idl::SOURCE_LIVE); break;
  }
  return s;
}

StateMessage from_idl(const tma_idl::AircraftState& s) {
  StateMessage m;
  m.id = s.id().to_string();
  m.callsign = s.callsign().to_string();
  m.icao_type = s.icao_type().to_string();
  m.role_code = static_cast<int>(s.role());
  m.role = s.role() == tma_idl::ROLE_DEPARTURE ? Role::Departure : Role::Arrival;
  m.time_s = s.time_s();
  m.lat_deg = s.position().lat_deg();
  m.lon_deg = s.position().lon_deg();
  m.altitude_msl_m = s.position().altitude_m();
  m.state.x_m = to_real(s.local_state().x_m());
  m.state.y_m = to_real(s.local_state().y_m());
  m.state.z_m = to_real(s.local_state().z_m());
  m.state.tas_mps = to_real(s.tas_mps());
  // The local heading when the source gave one (exact), else the compass heading.
  const double chi = s.local_state().chi_rad();
  m.state.chi_rad = std::isnan(chi) ? compass_deg_to_chi(s.heading_deg()) : to_real(chi);
  m.state.mass_kg = to_real(s.mass_kg());
  m.vertical_rate_mps = s.vertical_rate_mps();
  // NaN means "not known"; an infinite bearing is bad data and must stay visible as such
  // (compass_deg_to_chi turns any non-finite value into NaN), so validation rejects it.
  const double bearing_deg = s.intent().exit_bearing_deg();
  m.intent.desired_bearing_rad = std::isinf(bearing_deg) ? static_cast<real>(bearing_deg) : compass_deg_to_chi(bearing_deg);
  m.intent.target_alt_m = to_real(s.intent().target_altitude_m());
  m.intent.target_tas_mps = to_real(s.intent().target_tas_mps());
  m.emergency = s.emergency();
  switch (s.source()) {
    case tma_idl::SOURCE_REPLAY: m.source = StateSource::Replay; break;
    case tma_idl::SOURCE_LIVE: m.source = StateSource::Live; break;
    default: m.source = StateSource::Simulation; break;
  }
  return m;
}

} // namespace tma::dds
