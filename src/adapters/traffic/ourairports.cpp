#include "ourairports.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

#include "adapters/geodesy/local_frame.hpp"
#include "csv_table.hpp"
#include "number_text.hpp"
#include "rejection_log.hpp"
#include "source_units.hpp"
#include "track.hpp"

namespace tma::traffic {
namespace {

struct RunwayEnd {
  std::string ident;
  double lat_deg = 0;
  double lon_deg = 0;
  double elevation_m = kUnknown;
  double displaced_m = 0;
};

struct RunwayRow {
  RunwayEnd le;  ///< "low end" in OurAirports' terms
  RunwayEnd he;  ///< "high end"
};

double number_or(const std::string& cell, double fallback) {
  const ParsedNumber n = parse_number(cell);
  return n.status == NumberStatus::Ok ? n.value : fallback;
}

// One end's columns; false when it has no coordinates (helipads, unsurveyed strips).
bool read_end(const CsvTable& t, const std::string& prefix, RunwayEnd& end) {
  end.ident = std::string(trim_blanks(t.field(*t.column(prefix + "ident"))));
  end.lat_deg = number_or(t.field(*t.column(prefix + "latitude_deg")), kUnknown);
  end.lon_deg = number_or(t.field(*t.column(prefix + "longitude_deg")), kUnknown);
  end.elevation_m = number_or(t.field(*t.column(prefix + "elevation_ft")), kUnknown) * kFeetToMetres;
  end.displaced_m = number_or(t.field(*t.column(prefix + "displaced_threshold_ft")), 0.0) * kFeetToMetres;
  return !end.ident.empty() && is_known(end.lat_deg) && is_known(end.lon_deg);
}

std::vector<RunwayRow> read_rows(const std::filesystem::path& csv, const std::string& icao) {
  CsvTable table(csv, ',');
  const std::size_t ident_col = *table.column("airport_ident");
  const std::size_t closed_col = *table.column("closed");
  RejectionLog ignored(0);  // other airports' odd rows are not this airport's problem
  std::vector<RunwayRow> rows;
  while (table.next(ignored)) {
    if (trim_blanks(table.field(ident_col)) != icao) continue;
    if (number_or(table.field(closed_col), 0.0) != 0.0) continue;
    RunwayRow r;
    if (read_end(table, "le_", r.le) && read_end(table, "he_", r.he)) rows.push_back(r);
  }
  return rows;
}

// A core Runway for landing at `from` towards `to`, both in the local frame.
Runway make_runway(const RunwayEnd& from, const geodesy::LocalPoint& a, const geodesy::LocalPoint& b) {
  const double dx = b.x_m - a.x_m, dy = b.y_m - a.y_m;
  const double len = std::hypot(dx, dy);
  Runway r;
  r.name = from.ident;
  r.threshold_x_m = static_cast<real>(a.x_m + dx / len * from.displaced_m);
  r.threshold_y_m = static_cast<real>(a.y_m + dy / len * from.displaced_m);
  r.landing_chi_rad = static_cast<real>(std::atan2(dy, dx));
  r.length_m = static_cast<real>(len - from.displaced_m);
  return r;
}

std::string runway_names(const Airport& a) {
  std::string names;
  for (const Runway& r : a.runways) names += (names.empty() ? "" : ", ") + r.name;
  return names;
}

void check_in_use(const Airport& a, const std::string& name, const char* role, const std::filesystem::path& csv) {
  for (const Runway& r : a.runways) {
    if (r.name == name) return;
  }
  throw std::runtime_error(csv.string() + ": " + a.name + " has no runway end '" + name + "' for " + role +
                           " (ends: " + runway_names(a) + ")");
}

} // namespace

Airport load_ourairports_airport(const std::filesystem::path& csv, const std::string& icao,
                                 const AirportOptions& options) {
  const std::vector<RunwayRow> rows = read_rows(csv, icao);
  if (rows.empty()) {
    throw std::runtime_error(csv.string() + ": no open runway with coordinates for airport '" + icao + "'");
  }
  double lat_sum = 0, lon_sum = 0, highest_end_m = kUnknown;
  for (const RunwayRow& r : rows) {
    lat_sum += r.le.lat_deg + r.he.lat_deg;
    lon_sum += r.le.lon_deg + r.he.lon_deg;
    for (const RunwayEnd* e : {&r.le, &r.he}) {
      if (is_known(e->elevation_m)) {
        highest_end_m = is_known(highest_end_m) ? std::max(highest_end_m, e->elevation_m) : e->elevation_m;
      }
    }
  }
  Airport airport;
  airport.name = icao;
  airport.ref_lat_deg = options.ref_lat_deg.value_or(lat_sum / (2.0 * static_cast<double>(rows.size())));
  airport.ref_lon_deg = options.ref_lon_deg.value_or(lon_sum / (2.0 * static_cast<double>(rows.size())));
  airport.elevation_m = options.elevation_m.value_or(is_known(highest_end_m) ? highest_end_m : 0.0);
  airport.tma_radius_m = static_cast<real>(options.tma_radius_m);

  const geodesy::LocalFrame frame = geodesy::make_local_frame(airport);
  for (const RunwayRow& r : rows) {
    const geodesy::LocalPoint le = frame.to_model({r.le.lat_deg, r.le.lon_deg, airport.elevation_m});
    const geodesy::LocalPoint he = frame.to_model({r.he.lat_deg, r.he.lon_deg, airport.elevation_m});
    airport.runways.push_back(make_runway(r.le, le, he));
    airport.runways.push_back(make_runway(r.he, he, le));
  }
  airport.arrival_runway = options.arrival_runway.empty() ? airport.runways.front().name : options.arrival_runway;
  airport.departure_runway = options.departure_runway.empty() ? airport.runways.front().name : options.departure_runway;
  check_in_use(airport, airport.arrival_runway, "arrivals", csv);
  check_in_use(airport, airport.departure_runway, "departures", csv);
  return airport;
}

} // namespace tma::traffic
