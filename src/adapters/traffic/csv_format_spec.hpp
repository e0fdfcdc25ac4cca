#pragma once
/// @file csv_format_spec.hpp
/// @brief A CsvTrackFormat from short text settings, for command lines and config files:
/// columns as "key=name,..." and units by name.
#include <string>

#include "csv_track_reader.hpp"

namespace tma::traffic {

/// Sets columns from "key=name" pairs separated by commas, e.g.
/// "id=icao24,time=ts,lat=lat,lon=lon,alt=baroaltitude,gs=velocity,track=heading,vrate=vertrate".
/// Keys: id, time, lat, lon, alt, gs, track, vrate, callsign, type; an empty name ("track=")
/// means the file has no such column. Throws std::invalid_argument naming a bad pair and the
/// allowed keys.
void apply_csv_columns(const std::string& spec, CsvTrackFormat& format);

/// Units by name; each throws std::invalid_argument naming the value and the allowed ones.
AltitudeUnit parse_altitude_unit(const std::string& name);          ///< m, ft, FL
SpeedUnit parse_speed_unit(const std::string& name);                ///< mps, kt, kmh
VerticalRateUnit parse_vertical_rate_unit(const std::string& name); ///< mps, ftmin
TimeEncoding parse_time_encoding(const std::string& name);          ///< iso, s, ms

} // namespace tma::traffic
