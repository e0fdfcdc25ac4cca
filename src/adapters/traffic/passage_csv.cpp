#include "passage_csv.hpp"

#include <cmath>
#include <iomanip>
#include <sstream>
#include <string>

#include "utc_time.hpp"

namespace tma::traffic {
namespace {

constexpr double kRadToDegD = 180.0 / 3.14159265358979323846;

// RFC 4180: quote a field holding a comma, a quote or a line break, doubling its quotes.
std::string csv_field(const std::string& v) {
  if (v.find_first_of(",\"\n\r") == std::string::npos) return v;
  std::string q = "\"";
  for (char c : v) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

// Compass heading at the edge (SPEC C2: psi = 90 - chi), empty when unknown.
std::string compass_deg(double chi_rad) {
  if (!is_known(chi_rad)) return "";
  double psi = std::fmod(90.0 - chi_rad * kRadToDegD, 360.0);
  if (psi < 0) psi += 360.0;
  std::ostringstream s;
  s << std::fixed << std::setprecision(1) << psi;
  return s.str();
}

std::string fixed(double v, int digits) {
  if (!is_known(v)) return "";
  std::ostringstream s;
  s << std::fixed << std::setprecision(digits) << v;
  return s.str();
}

} // namespace

void write_passages_csv(std::ostream& out, const std::vector<TmaPassage>& passages) {
  out << "flight_id,callsign,role,role_source,icao_type,entry_time_utc,exit_time_utc,entry_time_s,exit_time_s,"
         "starts_inside,ends_inside,entry_lat_deg,entry_lon_deg,entry_x_m,entry_y_m,entry_z_m,entry_tas_mps,"
         "entry_heading_deg,points\n";
  for (const TmaPassage& p : passages) {
    const Track& t = p.track;
    const TrackPoint& e = p.entry;
    out << csv_field(t.flight_id) << ',' << csv_field(t.callsign) << ',' << to_string(t.role) << ','
        << csv_field(to_string(t.role_source)) << ',' << csv_field(t.icao_type) << ','
        << format_iso8601_utc(p.entry_time_s) << ',' << format_iso8601_utc(p.exit_time_s) << ','
        << fixed(p.entry_time_s, 1) << ',' << fixed(p.exit_time_s, 1) << ',' << (p.starts_inside ? 1 : 0) << ','
        << (p.ends_inside ? 1 : 0) << ',' << fixed(e.lat_deg, 6) << ',' << fixed(e.lon_deg, 6) << ','
        << fixed(e.x_m, 1) << ',' << fixed(e.y_m, 1) << ',' << fixed(e.z_m, 1) << ',' << fixed(e.tas_mps, 1) << ','
        << compass_deg(e.heading_chi_rad) << ',' << t.points.size() << '\n';
  }
}

} // namespace tma::traffic
