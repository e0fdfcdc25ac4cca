#include "scenario_config.hpp"

#include <filesystem>
#include <set>

#include "airport_config.hpp"
#include "wind_config.hpp"
#include "core/angles.hpp"
#include "core/entry_states.hpp"

namespace tma::config {

namespace {

std::string relative_to(const std::string& file, const std::string& target) {
  const std::filesystem::path t(target);
  if (t.is_absolute()) return target;
  return (std::filesystem::path(file).parent_path() / t).lexically_normal().string();
}

AircraftState read_initial_state(ConfigNode n, real mass_default) {
  AircraftState s;
  s.x_m = static_cast<real>(n.required_number("x_m", -200000, 200000));
  s.y_m = static_cast<real>(n.required_number("y_m", -200000, 200000));
  s.z_m = static_cast<real>(n.required_number("z_m", 0, 15000));
  s.tas_mps = static_cast<real>(n.required_number("tas_mps", 30, 320));
  s.chi_rad = compass_deg_to_chi(static_cast<real>(n.required_number("heading_deg", 0, 360)));
  s.mass_kg = static_cast<real>(n.number("mass_kg", mass_default, 1000, 700000));
  n.finish();
  return s;
}

}  // namespace

ScenarioConfig load_scenario_config(const std::string& path, const ModelSettings& model,
                                    const TypeResolver& resolve, const PerformanceLookup& perf) {
  ConfigNode root = ConfigNode::load_file(path);
  ScenarioConfig c;
  c.scenario.name = root.required_text("name");
  c.airport_path = relative_to(path, root.required_text("airport"));
  c.airport = load_airport_config(c.airport_path);
  c.solver_path = root.has("solver") ? relative_to(path, root.required_text("solver")) : std::string();
  c.independent = root.boolean("independent", false);
  c.scenario.max_steps = static_cast<int>(root.integer("max_steps", c.scenario.max_steps, 1, 100000));
  c.plant_seed = static_cast<std::uint64_t>(root.integer("plant_seed", 2, 0, 1LL << 62));
  c.wind = read_wind_settings(root.child("wind"));

  std::set<std::string> ids;
  for (ConfigNode& a : root.sequence("aircraft")) {
    ScenarioAircraft s;
    s.id = a.required_text("id");
    if (!ids.insert(s.id).second) throw ConfigError(path, a.key_path("id"), "duplicate aircraft id '" + s.id + "'");
    s.role = a.required_text("role", {"arrival", "departure"}) == "arrival" ? Role::Arrival : Role::Departure;
    s.type = a.text("type", "A320");
    s.perf_index = resolve(s.type);
    const PerformanceParams& p = perf(s.perf_index);
    s.entry_step = static_cast<int>(a.integer("entry_step", 0, 0, 100000));
    s.target_alt_m = static_cast<real>(a.number("target_altitude_m", s.target_alt_m, 500, 15000));
    s.target_tas_mps = static_cast<real>(a.number("target_tas_mps", s.target_tas_mps, 60, 300));
    s.emergency = a.boolean("emergency", false);
    if (s.emergency && s.role != Role::Arrival) {
      throw ConfigError(path, a.key_path("emergency"), "only an arrival can declare an emergency (it lands first)");
    }
    if (s.role == Role::Departure) {
      s.desired_bearing_rad = compass_deg_to_chi(static_cast<real>(a.required_number("desired_bearing_deg", 0, 360)));
    }
    if (a.has("initial")) {
      if (a.has("entry_fuel_kg") && a.child("initial").has("mass_kg")) {
        throw ConfigError(path, a.key_path("entry_fuel_kg"), "give the entry mass once: initial.mass_kg or entry_fuel_kg");
      }
      s.initial = read_initial_state(a.child("initial"), s.role == Role::Arrival ? arrival_mass_kg(p) : p.mtow_kg);
    } else if (s.role == Role::Arrival) {
      s.initial = arrival_entry_state(c.airport, model, p, static_cast<real>(a.required_number("entry_bearing_deg", 0, 360)));
      // An entry above (or below) the profile, as recorded arrivals often are: the guidance
      // must then stretch the path (flow_field: stretch_max_m).
      if (a.has("entry_altitude_m")) s.initial.z_m = static_cast<real>(a.required_number("entry_altitude_m", 300, 12000));
    } else {
      s.initial = departure_entry_state(c.airport, p);
    }
    // Fuel on board at entry (the report's low-fuel arrival): the model's mass above OEW is
    // its fuel, so the entry mass is OEW plus this, at most the type's MTOW.
    if (a.has("entry_fuel_kg")) {
      const double fuel = a.required_number("entry_fuel_kg", 1, 1e6);
      const double most = static_cast<double>(p.mtow_kg) - static_cast<double>(p.oew_kg);
      if (fuel > most) {
        throw ConfigError(path, a.key_path("entry_fuel_kg"),
                          std::to_string(static_cast<long long>(fuel)) + " kg is more than the " + s.type +
                              "'s MTOW less OEW (" + std::to_string(static_cast<long long>(most)) + " kg)");
      }
      s.initial.mass_kg = p.oew_kg + static_cast<real>(fuel);
    }
    a.finish();
    c.scenario.aircraft.push_back(s);
  }
  if (c.scenario.aircraft.empty()) throw ConfigError(path, "aircraft", "at least one aircraft is required");
  root.finish();
  return c;
}

} // namespace tma::config
