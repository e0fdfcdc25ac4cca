#include "csv_track_reader.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <unordered_map>

#include "csv_table.hpp"
#include "number_text.hpp"
#include "track_builder.hpp"
#include "utc_time.hpp"

namespace tma::traffic {
namespace {

bool is_missing(const std::string& cell, const std::vector<std::string>& missing_values) {
  const std::string_view v = trim_blanks(cell);
  return std::find(missing_values.begin(), missing_values.end(), v) != missing_values.end();
}

// One numeric cell: true with `value` set (kUnknown when the column is absent or the cell is
// a missing value and `required` is false); false when the row must be rejected (counted).
bool read_cell(const CsvTable& table, std::optional<std::size_t> column, const std::string& name,
               bool required, const std::vector<std::string>& missing_values, double& value,
               RejectionLog& log) {
  value = kUnknown;
  if (!column) return true;
  const std::string& cell = table.field(*column);
  if (is_missing(cell, missing_values)) {
    if (!required) return true;
    log.add(Reject::MissingField, table.where() + ": no value in column '" + name + "'");
    return false;
  }
  const ParsedNumber n = parse_number(cell);
  if (n.status == NumberStatus::Ok) {
    value = n.value;
    return true;
  }
  if (n.status == NumberStatus::NonFinite && !required) {
    log.add(Reject::NonFiniteOptional, table.where() + ": column '" + name + "' has \"" + cell + "\"");
    return true;
  }
  const Reject reason = n.status == NumberStatus::NonFinite ? Reject::NonFiniteValue : Reject::BadNumber;
  log.add(reason, table.where() + ": column '" + name + "' has \"" + cell + "\"");
  return false;
}

bool read_time(const CsvTable& table, std::size_t column, const CsvTrackFormat& f, double& time_s,
               RejectionLog& log) {
  const std::string& cell = table.field(column);
  if (f.time_encoding == TimeEncoding::Iso8601) {
    const std::optional<double> t = parse_iso8601_utc(cell);
    if (!t || !is_plausible_utc(*t)) {
      log.add(Reject::BadTime, table.where() + ": column '" + f.time_column + "' has \"" + cell +
                                   "\" (expected YYYY-MM-DDTHH:MM:SSZ)");
      return false;
    }
    time_s = *t;
    return true;
  }
  if (!read_cell(table, column, f.time_column, true, f.missing_values, time_s, log)) return false;
  if (f.time_encoding == TimeEncoding::EpochMilliseconds) time_s /= 1000.0;
  if (!is_plausible_utc(time_s)) {
    log.add(Reject::BadTime, table.where() + ": column '" + f.time_column + "' has \"" + cell +
                                 "\", not a time from 1970 to 2100 (wrong encoding?)");
    return false;
  }
  return true;
}

} // namespace

CsvTrackFormat trrrj_positions_format() {
  CsvTrackFormat f;
  f.ground_speed_column = "speed_gnd";
  f.track_column = "track_gnd";
  f.vertical_rate_column = "vert_speed";
  return f;
}

ReadResult read_csv_tracks(const std::filesystem::path& file, const CsvTrackFormat& f) {
  CsvTable table(file, f.delimiter);
  // Look every configured column up before the first row, so a misnamed column fails at once.
  const std::size_t id_col = *table.column(f.flight_id_column);
  const std::size_t time_col = *table.column(f.time_column);
  const std::size_t lat_col = *table.column(f.lat_column);
  const std::size_t lon_col = *table.column(f.lon_column);
  const auto alt_col = table.column(f.altitude_column);
  const auto gs_col = table.column(f.ground_speed_column);
  const auto track_col = table.column(f.track_column);
  const auto vr_col = table.column(f.vertical_rate_column);
  const auto callsign_col = table.column(f.callsign_column);
  const auto type_col = table.column(f.icao_type_column);

  ReadResult result;
  TrackBuilder builder;
  const std::string source = file.string();
  while (table.next(result.rejections)) {
    const std::string id(trim_blanks(table.field(id_col)));
    if (id.empty() || is_missing(id, f.missing_values)) {
      result.rejections.add(Reject::MissingField, table.where() + ": no flight id");
      continue;
    }
    TrackPoint p;
    double alt = kUnknown, gs = kUnknown, trk = kUnknown, vr = kUnknown;
    RejectionLog& log = result.rejections;
    if (!read_time(table, time_col, f, p.time_s, log) ||
        !read_cell(table, lat_col, f.lat_column, true, f.missing_values, p.lat_deg, log) ||
        !read_cell(table, lon_col, f.lon_column, true, f.missing_values, p.lon_deg, log) ||
        !read_cell(table, alt_col, f.altitude_column, false, f.missing_values, alt, log) ||
        !read_cell(table, gs_col, f.ground_speed_column, false, f.missing_values, gs, log) ||
        !read_cell(table, track_col, f.track_column, false, f.missing_values, trk, log) ||
        !read_cell(table, vr_col, f.vertical_rate_column, false, f.missing_values, vr, log)) {
      continue;
    }
    if (p.lat_deg < -90 || p.lat_deg > 90 || p.lon_deg < -180 || p.lon_deg > 180) {
      log.add(Reject::CoordinateOutOfRange, table.where() + ": lat " + std::to_string(p.lat_deg) + ", lon " +
                                                std::to_string(p.lon_deg));
      continue;
    }
    p.altitude_msl_m = to_metres(alt, f.altitude_unit);
    p.ground_speed_mps = to_mps(gs, f.speed_unit);
    p.track_true_deg = is_known(trk) ? wrap_degrees_360(trk) : kUnknown;
    p.vertical_rate_mps = to_mps(vr, f.vertical_rate_unit);

    Track& t = builder.track(id, source);
    if (callsign_col && t.callsign.empty()) t.callsign = std::string(trim_blanks(table.field(*callsign_col)));
    if (type_col && t.icao_type.empty()) t.icao_type = std::string(trim_blanks(table.field(*type_col)));
    t.points.push_back(p);
    ++result.points;
  }
  if (!table.damage().empty()) {
    result.rejections.add(Reject::MalformedRecord, table.where() + ": file ends early: " + table.damage());
  }
  result.records = table.rows_seen();
  result.tracks = std::move(builder).finish();
  return result;
}

void join_csv_flight_table(std::vector<Track>& tracks, const std::filesystem::path& file,
                           const CsvFlightTableFormat& f, const std::string& airport_icao, RejectionLog& log) {
  CsvTable table(file, f.delimiter);
  const std::size_t id_col = *table.column(f.flight_id_column);
  const auto callsign_col = table.column(f.callsign_column);
  const auto type_col = table.column(f.icao_type_column);
  const auto origin_col = table.column(f.origin_column);
  const auto dest_col = table.column(f.destination_column);
  std::unordered_map<std::string, Track*> by_id;
  for (Track& t : tracks) by_id.emplace(t.flight_id, &t);
  auto cell = [&](std::optional<std::size_t> c) {
    // "NA" is how R (the trrrj exporter) writes a missing value.
    std::string v = c ? std::string(trim_blanks(table.field(*c))) : std::string();
    return v == "NA" ? std::string() : v;
  };
  while (table.next(log)) {
    const auto it = by_id.find(std::string(trim_blanks(table.field(id_col))));
    if (it == by_id.end()) continue;  // a flight without positions: nothing to annotate
    Track& t = *it->second;
    if (const std::string cs = cell(callsign_col); !cs.empty()) t.callsign = cs;
    if (const std::string ty = cell(type_col); !ty.empty()) t.icao_type = ty;
    const std::string origin = cell(origin_col), dest = cell(dest_col);
    if (dest == airport_icao || origin == airport_icao) {
      t.role = dest == airport_icao ? TrackRole::Arrival : TrackRole::Departure;
      t.role_source = RoleSource::FlightRecord;
    }
  }
}

} // namespace tma::traffic
