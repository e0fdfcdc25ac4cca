#include "state_message.hpp"

#include "adapters/dds/real_conversion.hpp"

namespace tma::tools {

dds::StateMessage state_message(const replay::ReplayFlight& f, const replay::ReplaySample& s) {
  dds::StateMessage m;
  m.id = f.id;
  m.callsign = f.callsign;
  m.icao_type = f.icao_type;
  m.role = f.role;
  m.role_code = static_cast<int>(f.role);
  m.time_s = s.time_s;
  m.lat_deg = s.lat_deg;
  m.lon_deg = s.lon_deg;
  m.altitude_msl_m = s.altitude_msl_m;
  m.state = s.state;
  m.vertical_rate_mps = s.vertical_rate_mps;
  // The recorded exit stands in for the flight plan's exit fix; targets keep the SPEC
  // defaults (FlightIntent), which a recording cannot tell.
  m.intent.desired_bearing_rad = dds::to_real(f.exit_bearing_chi_rad);
  if (f.role == Role::Arrival) m.intent = dds::no_intent();  // departure-only fields
  m.source = dds::StateSource::Replay;
  return m;
}

} // namespace tma::tools
