#include "dataset_cli.hpp"

#include <iostream>
#include <optional>
#include <stdexcept>

#include "adapters/traffic/csv_format_spec.hpp"
#include "adapters/traffic/utc_time.hpp"

namespace tma::tools {
DatasetCli::DatasetCli(CLI::App& app, DatasetOptions& o, double default_radius_km)
    : o_(o), radius_km_(default_radius_km) {
  app.add_option("--format", format_, "data set format: sfo-swim, csv (trrrj columns), json-records")
      ->capture_default_str();
  app.add_option("--data", o.dataset.path, "SWIM folder, or the CSV / JSON records file")->required();
  app.add_option("--flights", o.dataset.flight_table, "csv: per-flight table (callsign, type, adep, ades)");
  app.add_option("--airport", o.dataset.airport_icao, "ICAO code, e.g. KSFO")->required();
  app.add_option("--runways", o.runways_csv, "OurAirports runways.csv")->capture_default_str();
  app.add_option("--arrival-runway", o.airport.arrival_runway, "runway end in use for arrivals, e.g. 28L");
  app.add_option("--departure-runway", o.airport.departure_runway, "runway end in use for departures, e.g. 1R");
  app.add_option("--radius-km", radius_km_, "TMA radius about the ARP, km")->check(CLI::Range(1.0, 500.0))
      ->capture_default_str();
  app.add_option("--from", from_, "window start: ISO 8601 UTC (2020-03-02T14:00:00Z) or epoch s");
  app.add_option("--to", to_, "window end (exclusive), same forms");
  app.add_option("--wind-u", o.cleaning.wind_u_mps, "nominal wind towards east, m/s (for TAS)");
  app.add_option("--wind-v", o.cleaning.wind_v_mps, "nominal wind towards north, m/s (for TAS)");
  app.add_flag("--sfo-approach", o.dataset.sfo.merge_approach, "sfo-swim: add the 4 s final-approach points");
  app.add_flag("--no-source-track", no_source_track_,
               "derive the course from positions even where the source gives one (e.g. the EGKK file)");
  app.add_option("--csv-columns", csv_columns_,
                 "csv: columns as key=name,... (keys id, time, lat, lon, alt, gs, track, vrate, callsign, type); "
                 "default the trrrj names");
  app.add_option("--csv-altitude-unit", csv_alt_, "csv: m, ft or FL")->capture_default_str();
  app.add_option("--csv-speed-unit", csv_speed_, "csv: mps, kt or kmh")->capture_default_str();
  app.add_option("--csv-vertical-rate-unit", csv_vrate_, "csv: mps or ftmin")->capture_default_str();
  app.add_option("--csv-time", csv_time_, "csv: iso, s (epoch) or ms (epoch)")->capture_default_str();
}

std::string DatasetCli::finish() {
  const auto fmt = traffic::parse_dataset_format(format_);
  if (!fmt) return "--format '" + format_ + "' is not one of sfo-swim, csv, json-records";
  o_.dataset.format = *fmt;
  if (!from_.empty() && !(o_.window.from_s = traffic::parse_time_bound(from_))) {
    return "--from '" + from_ + "' is not a time (ISO 8601 UTC or epoch s)";
  }
  if (!to_.empty() && !(o_.window.to_s = traffic::parse_time_bound(to_))) {
    return "--to '" + to_ + "' is not a time (ISO 8601 UTC or epoch s)";
  }
  if (o_.window.from_s && o_.window.to_s && *o_.window.to_s <= *o_.window.from_s) return "--to must be after --from";
  o_.airport.tma_radius_m = radius_km_ * 1000.0;
  try {
    traffic::apply_csv_columns(csv_columns_, o_.dataset.csv);
    o_.dataset.csv.altitude_unit = traffic::parse_altitude_unit(csv_alt_);
    o_.dataset.csv.speed_unit = traffic::parse_speed_unit(csv_speed_);
    o_.dataset.csv.vertical_rate_unit = traffic::parse_vertical_rate_unit(csv_vrate_);
    o_.dataset.csv.time_encoding = traffic::parse_time_encoding(csv_time_);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  if (no_source_track_) {
    o_.dataset.csv.track_column.clear();
    o_.dataset.json.track_key.clear();
  }
  return {};
}

bool DatasetCli::parse(CLI::App& app, int argc, char** argv, const char* tool, int& exit_code) {
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    exit_code = app.exit(e);
    return false;
  }
  if (const std::string error = finish(); !error.empty()) {
    std::cerr << tool << ": " << error << "\n";
    exit_code = 2;
    return false;
  }
  return true;
}

} // namespace tma::tools
