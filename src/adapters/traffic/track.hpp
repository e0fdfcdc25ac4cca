#pragma once
/// @file track.hpp
/// @brief A recorded flight: identity, role and timestamped points, as read from a data set
/// and then cleaned (track_cleaner.hpp).
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

namespace tma::traffic {

/// Marks a value the source does not give. NaN, so that interpolating with an unknown value
/// gives an unknown value without a branch per field.
constexpr double kUnknown = std::numeric_limits<double>::quiet_NaN();
inline bool is_known(double v) { return !std::isnan(v); }

/// Arrival or departure at the airport of interest; Unknown when neither the flight record
/// nor the track's shape says (an overflight, a local calibration flight).
enum class TrackRole : std::uint8_t { Unknown, Arrival, Departure };
/// Where the role came from.
enum class RoleSource : std::uint8_t { None, FlightRecord, TrackShape };

const char* to_string(TrackRole role);
const char* to_string(RoleSource source);

/// Which point values were not measured but derived by cleaning (bit flags).
enum DerivedFlag : std::uint8_t {
  kDerivedNone = 0,
  kDerivedTrack = 1 << 0,         ///< course from positions
  kDerivedGroundSpeed = 1 << 1,   ///< ground speed from positions
  kDerivedVerticalRate = 1 << 2,  ///< vertical rate from altitudes
  kDerivedAltitude = 1 << 3,      ///< altitude interpolated over a gap in the source
  kInterpolated = 1 << 4,         ///< the whole point is interpolated (clip boundary, resampling)
};

/// One timestamped position. Readers fill the geodetic part; localisation (localise.hpp) fills
/// the local-frame part; values a source lacks are kUnknown until cleaning derives them.
struct TrackPoint {
  // As recorded (SI, converted from the source's units by the reader).
  double time_s = 0;                     ///< UTC, seconds since 1970-01-01
  double lat_deg = 0;
  double lon_deg = 0;
  double altitude_msl_m = kUnknown;      ///< above mean sea level
  double ground_speed_mps = kUnknown;
  double track_true_deg = kUnknown;      ///< course over ground, deg clockwise from true north
  double vertical_rate_mps = kUnknown;   ///< positive up

  // Local model frame of the airport (SPEC C1/C2), after localisation.
  double x_m = kUnknown;                 ///< east of the ARP
  double y_m = kUnknown;                 ///< north of the ARP
  double z_m = kUnknown;                 ///< height above field elevation
  double track_chi_rad = kUnknown;       ///< course over ground, CCW from east
  double heading_chi_rad = kUnknown;     ///< air heading: course corrected for the wind
  double tas_mps = kUnknown;             ///< true airspeed along the flight path

  std::uint8_t derived = kDerivedNone;   ///< DerivedFlag bits
};

/// One flight's track.
struct Track {
  std::string flight_id;   ///< unique in its data set
  std::string callsign;    ///< "" when unknown
  std::string icao_type;   ///< ICAO aircraft type designator, "" when unknown
  TrackRole role = TrackRole::Unknown;
  RoleSource role_source = RoleSource::None;
  std::string source;      ///< file it came from, for messages
  std::vector<TrackPoint> points;
};

} // namespace tma::traffic
