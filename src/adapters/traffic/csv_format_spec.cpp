#include "csv_format_spec.hpp"

#include <stdexcept>
#include <string_view>

#include "number_text.hpp"

namespace tma::traffic {
namespace {

std::string* column_of(const std::string& key, CsvTrackFormat& f) {
  if (key == "id") return &f.flight_id_column;
  if (key == "time") return &f.time_column;
  if (key == "lat") return &f.lat_column;
  if (key == "lon") return &f.lon_column;
  if (key == "alt") return &f.altitude_column;
  if (key == "gs") return &f.ground_speed_column;
  if (key == "track") return &f.track_column;
  if (key == "vrate") return &f.vertical_rate_column;
  if (key == "callsign") return &f.callsign_column;
  if (key == "type") return &f.icao_type_column;
  return nullptr;
}

[[noreturn]] void bad_value(const char* what, const std::string& name, const char* allowed) {
  throw std::invalid_argument(std::string(what) + " '" + name + "' is not one of " + allowed);
}

} // namespace

void apply_csv_columns(const std::string& spec, CsvTrackFormat& f) {
  std::string_view rest = spec;
  while (!rest.empty()) {
    const std::size_t comma = rest.find(',');
    const std::string_view pair = trim_blanks(rest.substr(0, comma));
    rest = comma == std::string_view::npos ? std::string_view() : rest.substr(comma + 1);
    if (pair.empty()) continue;
    const std::size_t eq = pair.find('=');
    const std::string key(trim_blanks(pair.substr(0, eq)));
    std::string* column = eq == std::string_view::npos ? nullptr : column_of(key, f);
    if (!column) {
      throw std::invalid_argument("CSV column setting '" + std::string(pair) +
                                  "': expected key=name with key one of id, time, lat, lon, alt, gs, track, "
                                  "vrate, callsign, type");
    }
    *column = std::string(trim_blanks(pair.substr(eq + 1)));
  }
  for (const std::string* required : {&f.flight_id_column, &f.time_column, &f.lat_column, &f.lon_column}) {
    if (required->empty()) throw std::invalid_argument("CSV columns: id, time, lat and lon cannot be empty");
  }
}

AltitudeUnit parse_altitude_unit(const std::string& name) {
  if (name == "m") return AltitudeUnit::Metres;
  if (name == "ft") return AltitudeUnit::Feet;
  if (name == "FL") return AltitudeUnit::HundredsOfFeet;
  bad_value("altitude unit", name, "m, ft, FL");
}

SpeedUnit parse_speed_unit(const std::string& name) {
  if (name == "mps") return SpeedUnit::MetresPerSecond;
  if (name == "kt") return SpeedUnit::Knots;
  if (name == "kmh") return SpeedUnit::KilometresPerHour;
  bad_value("speed unit", name, "mps, kt, kmh");
}

VerticalRateUnit parse_vertical_rate_unit(const std::string& name) {
  if (name == "mps") return VerticalRateUnit::MetresPerSecond;
  if (name == "ftmin") return VerticalRateUnit::FeetPerMinute;
  bad_value("vertical rate unit", name, "mps, ftmin");
}

TimeEncoding parse_time_encoding(const std::string& name) {
  if (name == "iso") return TimeEncoding::Iso8601;
  if (name == "s") return TimeEncoding::EpochSeconds;
  if (name == "ms") return TimeEncoding::EpochMilliseconds;
  bad_value("time encoding", name, "iso, s, ms");
}

} // namespace tma::traffic
