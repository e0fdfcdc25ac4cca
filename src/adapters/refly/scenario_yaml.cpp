#include "scenario_yaml.hpp"

#include <cstdint>
#include <fstream>
#include <iomanip>
#include <stdexcept>

#include "adapters/traffic/utc_time.hpp"
#include "core/angles.hpp"

namespace tma::refly {
namespace {

std::ofstream open_out(const std::string& path) {
  std::ofstream out(path);
  if (!out) throw std::runtime_error(path + ": cannot write");
  out << std::setprecision(10);
  return out;
}

/// A double-quoted YAML scalar.
std::string quoted(const std::string& s) {
  std::string q = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') q += '\\';
    q += c;
  }
  return q + "\"";
}

} // namespace

void write_airport_yaml(const std::string& path, const Airport& a) {
  std::ofstream out = open_out(path);
  out << "# Written by tma-refly: the airport file it was given, with the runways in use it chose.\n";
  out << "name: " << quoted(a.name) << "\n";
  out << "reference: {lat_deg: " << a.ref_lat_deg << ", lon_deg: " << a.ref_lon_deg
      << ", elevation_m: " << a.elevation_m << "}\n";
  out << "tma_radius_m: " << a.tma_radius_m << "\n";
  out << "runways:\n";
  for (const Runway& r : a.runways) {
    out << "  - {name: " << quoted(r.name) << ", threshold_x_m: " << r.threshold_x_m
        << ", threshold_y_m: " << r.threshold_y_m << ", landing_heading_deg: " << chi_to_compass_deg(r.landing_chi_rad)
        << ", length_m: " << r.length_m << "}\n";
  }
  out << "arrival_runway: " << quoted(a.arrival_runway) << "\n";
  out << "departure_runway: " << quoted(a.departure_runway) << "\n";
  if (!out) throw std::runtime_error(path + ": write failed");
}

void write_scenario_yaml(const std::string& path, const ReflyScenario& s, const std::string& airport_file,
                         const std::string& solver_file, const std::string& wind_yaml, std::uint64_t plant_seed) {
  std::ofstream out = open_out(path);
  out << "# Written by tma-refly: the recorded window " << traffic::format_iso8601_utc(s.from_s) << " to "
      << traffic::format_iso8601_utc(s.to_s) << " at " << s.airport.name << ", step 0 at its start, "
      << s.dt_s << " s a step.\n";
  out << "# Arrival runway " << s.airport.arrival_runway << " (" << s.arrival_runway_why << "), departure runway "
      << s.airport.departure_runway << " (" << s.departure_runway_why << ").\n";
  out << "name: " << quoted(s.scenario.name) << "\n";
  out << "airport: " << quoted(airport_file) << "\n";
  if (!solver_file.empty()) out << "solver: " << quoted(solver_file) << "\n";
  out << "max_steps: " << s.scenario.max_steps << "\n";
  out << "plant_seed: " << plant_seed << "\n";
  out << "wind: " << wind_yaml << "\n";
  out << "aircraft:\n";
  for (std::size_t i = 0; i < s.scenario.aircraft.size(); ++i) {
    const ScenarioAircraft& a = s.scenario.aircraft[i];
    const ReflyFlight& f = s.flights[i];
    out << "  # " << to_string(f.start) << " at " << traffic::format_iso8601_utc(f.start_time_s)
        << (f.surrogate ? ", surrogate " + f.model_type : std::string()) << "\n";
    out << "  - {id: " << quoted(a.id) << ", role: " << (a.role == Role::Arrival ? "arrival" : "departure")
        << ", type: " << quoted(a.type) << ", entry_step: " << a.entry_step;
    if (a.role == Role::Departure) {
      out << ", desired_bearing_deg: " << chi_to_compass_deg(a.desired_bearing_rad)
          << ", target_altitude_m: " << a.target_alt_m << ", target_tas_mps: " << a.target_tas_mps;
    }
    out << ",\n     initial: {x_m: " << a.initial.x_m << ", y_m: " << a.initial.y_m << ", z_m: " << a.initial.z_m
        << ", tas_mps: " << a.initial.tas_mps << ", heading_deg: " << chi_to_compass_deg(a.initial.chi_rad)
        << ", mass_kg: " << a.initial.mass_kg << "}}\n";
  }
  if (!out) throw std::runtime_error(path + ": write failed");
}

} // namespace tma::refly
