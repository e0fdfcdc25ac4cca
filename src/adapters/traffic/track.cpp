#include "track.hpp"

namespace tma::traffic {

const char* to_string(TrackRole role) {
  switch (role) {
    case TrackRole::Arrival: return "arrival";
    case TrackRole::Departure: return "departure";
    case TrackRole::Unknown: break;
  }
  return "unknown";
}

const char* to_string(RoleSource source) {
  switch (source) {
    case RoleSource::FlightRecord: return "flight record";
    case RoleSource::TrackShape: return "track shape";
    case RoleSource::None: break;
  }
  return "none";
}

} // namespace tma::traffic
