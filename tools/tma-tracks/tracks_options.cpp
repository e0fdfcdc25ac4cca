#include "tracks_options.hpp"

#include <iostream>
#include <stdexcept>

#include <CLI/CLI.hpp>

#include "adapters/traffic/csv_format_spec.hpp"
#include "adapters/traffic/number_text.hpp"
#include "adapters/traffic/utc_time.hpp"

namespace tma::tools {
namespace {

// A window bound: ISO 8601 UTC or seconds since 1970.
std::optional<double> parse_time_bound(const std::string& text) {
  if (const auto iso = traffic::parse_iso8601_utc(text)) return iso;
  const traffic::ParsedNumber n = traffic::parse_number(text);
  if (n.status == traffic::NumberStatus::Ok) return n.value;
  return std::nullopt;
}

} // namespace

std::optional<TracksOptions> parse_tracks_options(int argc, char** argv, int& exit_code) {
  TracksOptions o;
  CLI::App app{"tma-tracks: the flights of a recorded data set that enter the TMA, with their role, type and "
               "entry/exit times (UTC)"};
  std::string format = "sfo-swim", from, to, select = "entered";
  double radius_km = 30;
  bool no_source_track = false;
  o.runways_csv = "../shared/data/airports/ourairports-runways.csv";
  app.add_option("--format", format, "data set format: sfo-swim, csv (trrrj columns), json-records")
      ->capture_default_str();
  app.add_option("--data", o.dataset.path, "SWIM folder, or the CSV / JSON records file")->required();
  app.add_option("--flights", o.dataset.flight_table, "csv: per-flight table (callsign, type, adep, ades)");
  app.add_option("--airport", o.dataset.airport_icao, "ICAO code, e.g. KSFO")->required();
  app.add_option("--runways", o.runways_csv, "OurAirports runways.csv")->capture_default_str();
  app.add_option("--arrival-runway", o.arrival_runway, "runway end in use for arrivals, e.g. 28L");
  app.add_option("--departure-runway", o.departure_runway, "runway end in use for departures, e.g. 1R");
  app.add_option("--radius-km", radius_km, "TMA radius about the ARP, km")->check(CLI::Range(1.0, 500.0))
      ->capture_default_str();
  app.add_option("--from", from, "window start: ISO 8601 UTC (2020-03-02T14:00:00Z) or epoch s");
  app.add_option("--to", to, "window end (exclusive), same forms");
  app.add_option("--select", select, "entered: entry in the window; active: in the TMA during the window")
      ->check(CLI::IsMember({"entered", "active"}))
      ->capture_default_str();
  app.add_option("--wind-u", o.cleaning.wind_u_mps, "nominal wind towards east, m/s (for TAS)");
  app.add_option("--wind-v", o.cleaning.wind_v_mps, "nominal wind towards north, m/s (for TAS)");
  app.add_flag("--sfo-approach", o.dataset.sfo.merge_approach, "sfo-swim: add the 4 s final-approach points");
  app.add_flag("--no-source-track", no_source_track,
               "derive the course from positions even where the source gives one (e.g. the EGKK file)");
  std::string csv_columns, csv_alt = "ft", csv_speed = "kt", csv_vrate = "ftmin", csv_time = "iso";
  app.add_option("--csv-columns", csv_columns,
                 "csv: columns as key=name,... (keys id, time, lat, lon, alt, gs, track, vrate, callsign, type); "
                 "default the trrrj names");
  app.add_option("--csv-altitude-unit", csv_alt, "csv: m, ft or FL")->capture_default_str();
  app.add_option("--csv-speed-unit", csv_speed, "csv: mps, kt or kmh")->capture_default_str();
  app.add_option("--csv-vertical-rate-unit", csv_vrate, "csv: mps or ftmin")->capture_default_str();
  app.add_option("--csv-time", csv_time, "csv: iso, s (epoch) or ms (epoch)")->capture_default_str();
  app.add_option("--csv", o.csv_out, "write the selected flights to this CSV file");
  app.add_flag("--quiet", o.quiet, "print the summary only");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    exit_code = app.exit(e);
    return std::nullopt;
  }
  auto fail = [&](const std::string& message) {
    std::cerr << "tma-tracks: " << message << "\n";
    exit_code = 2;
    return std::nullopt;
  };
  const auto fmt = traffic::parse_dataset_format(format);
  if (!fmt) return fail("--format '" + format + "' is not one of sfo-swim, csv, json-records");
  o.dataset.format = *fmt;
  if (!from.empty() && !(o.from_s = parse_time_bound(from))) return fail("--from '" + from + "' is not a time");
  if (!to.empty() && !(o.to_s = parse_time_bound(to))) return fail("--to '" + to + "' is not a time");
  if (o.from_s && o.to_s && *o.to_s <= *o.from_s) return fail("--to must be after --from");
  o.tma_radius_m = radius_km * 1000.0;
  o.select = select == "active" ? WindowSelect::Active : WindowSelect::Entered;
  try {
    traffic::apply_csv_columns(csv_columns, o.dataset.csv);
    o.dataset.csv.altitude_unit = traffic::parse_altitude_unit(csv_alt);
    o.dataset.csv.speed_unit = traffic::parse_speed_unit(csv_speed);
    o.dataset.csv.vertical_rate_unit = traffic::parse_vertical_rate_unit(csv_vrate);
    o.dataset.csv.time_encoding = traffic::parse_time_encoding(csv_time);
  } catch (const std::invalid_argument& e) {
    return fail(e.what());
  }
  if (no_source_track) {
    o.dataset.csv.track_column.clear();
    o.dataset.json.track_key.clear();
  }
  return o;
}

} // namespace tma::tools
