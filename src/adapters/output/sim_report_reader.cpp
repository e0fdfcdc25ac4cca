#include "sim_report_reader.hpp"

#include <cmath>
#include <fstream>
#include <limits>
#include <map>
#include <stdexcept>
#include <utility>

#include <nlohmann/json.hpp>

#include "adapters/performance/csv_table.hpp"
#include "core/angles.hpp"

namespace tma::output {

namespace {

/// One JSON object (a copy: the files are small) and where it sits, so that every error
/// names the file and the key.
class JsonFields {
 public:
  JsonFields(std::string file, nlohmann::json object, std::string where)
      : file_(std::move(file)), object_(std::move(object)), where_(std::move(where)) {
    if (!object_.is_object()) fail("", "is not an object");
  }

  const nlohmann::json& at(const std::string& key, nlohmann::json::value_t type) const {
    const auto it = object_.find(key);
    if (it == object_.end()) fail(key, "is missing");
    const bool number_ok = type == nlohmann::json::value_t::number_float && it->is_number();
    if (it->type() != type && !number_ok) fail(key, "has the wrong type");
    return *it;
  }
  JsonFields child(const std::string& key) const {
    return JsonFields(file_, at(key, nlohmann::json::value_t::object), name(key));
  }
  std::string text(const std::string& key) const { return at(key, nlohmann::json::value_t::string).get<std::string>(); }
  std::string text_or(const std::string& key, const std::string& fallback) const {
    return object_.contains(key) ? text(key) : fallback;
  }
  double number(const std::string& key) const { return at(key, nlohmann::json::value_t::number_float).get<double>(); }
  /// null (written for an infinite distance) reads as infinity.
  double number_or_infinity(const std::string& key) const {
    const auto it = object_.find(key);
    if (it != object_.end() && it->is_null()) return std::numeric_limits<double>::infinity();
    return number(key);
  }
  double number_or(const std::string& key, double fallback) const {
    return object_.contains(key) ? number(key) : fallback;
  }
  int integer(const std::string& key) const {
    const double v = number(key);
    if (v != std::floor(v) || std::fabs(v) > 1e9) fail(key, "is not an integer");
    return static_cast<int>(v);
  }
  /// A string that must be one of `names`; returns its index.
  std::size_t one_of(const std::string& key, const std::vector<std::string>& names) const {
    const std::string v = text(key);
    std::string allowed;
    for (std::size_t i = 0; i < names.size(); ++i) {
      if (names[i] == v) return i;
      allowed += (i == 0 ? "" : ", ") + names[i];
    }
    fail(key, "is '" + v + "', allowed: " + allowed);
  }
  std::string name(const std::string& key) const { return where_.empty() ? key : where_ + "." + key; }
  [[noreturn]] void fail(const std::string& key, const std::string& what) const {
    const std::string k = key.empty() ? where_ : name(key);
    throw std::runtime_error(file_ + ": key '" + (k.empty() ? std::string("(top level)") : k) + "' " + what);
  }

 private:
  std::string file_;
  nlohmann::json object_;
  std::string where_;
};

AircraftResult read_aircraft(const JsonFields& o) {
  AircraftResult a;
  a.id = o.text("id");
  a.type = o.text("type");
  a.role = o.one_of("role", {"arrival", "departure"}) == 0 ? Role::Arrival : Role::Departure;
  const std::vector<std::string> outcomes = {outcome_name(Outcome::NotEntered), outcome_name(Outcome::Flying),
                                             outcome_name(Outcome::Landed), outcome_name(Outcome::Exited),
                                             outcome_name(Outcome::Failed)};
  a.outcome = static_cast<Outcome>(o.one_of("outcome", outcomes));
  a.failure = o.text_or("failure", "");
  a.entry_step = o.integer("entry_step");
  a.release_delay_steps = a.role == Role::Departure ? o.integer("release_delay_steps") : 0;
  a.finish_step = o.integer("finish_step");
  a.fuel_kg = o.number("fuel_kg");
  a.time_in_tma_s = o.number("time_in_tma_s");
  a.min_separation_m = o.number_or_infinity("min_separation_m");
  a.min_distance_m = o.number_or_infinity("min_distance_m");
  a.separation_losses = o.integer("separation_losses");
  a.envelope_violations = o.integer("envelope_violations");
  a.final_bearing_error_deg = o.number_or("exit_bearing_error_deg", 0.0);
  return a;
}

}  // namespace

RunResults read_results_json(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot open the file (tma-sim writes it into its --out folder)");
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(in);
  } catch (const nlohmann::json::parse_error& e) {
    throw std::runtime_error(path + ": not valid JSON: " + e.what());  // names the line and column
  }
  const JsonFields root(path, j, "");
  RunResults r;
  r.info.scenario = root.text("scenario");
  r.info.airport = root.text("airport");
  const JsonFields solver = root.child("solver");
  r.info.solver = solver.text("profile");
  r.info.backend = solver.text("backend");
  r.info.particles = solver.integer("particles");
  r.info.iterations = solver.integer("iterations");
  r.info.seed = static_cast<std::uint64_t>(solver.number("seed"));
  r.info.dt_s = solver.number("dt_s");
  const JsonFields totals = root.child("totals");
  r.result.steps_run = totals.integer("steps");
  r.result.landed = totals.integer("landed");
  r.result.exited = totals.integer("exited");
  r.result.failed = totals.integer("failed");
  r.result.total_fuel_kg = totals.number("fuel_kg");
  r.result.separation_losses = totals.integer("separation_losses");
  r.result.mean_solve_ms = totals.number("mean_solve_ms");
  r.result.max_solve_ms = totals.number("max_solve_ms");
  const nlohmann::json& list = root.at("aircraft", nlohmann::json::value_t::array);
  for (std::size_t i = 0; i < list.size(); ++i) {
    r.result.aircraft.push_back(read_aircraft(JsonFields(path, list[i], "aircraft[" + std::to_string(i) + "]")));
  }
  return r;
}

std::vector<TrajectoryRow> read_trajectory_csv(const std::string& path) {
  // The OpenAP reader's strict table: it names the file, the line and the column of a short
  // row or a cell that is not a number.
  const performance::CsvTable t = performance::CsvTable::load(path);
  const std::size_t c_step = t.column("step"), c_time = t.column("time_s"), c_id = t.column("id");
  const std::size_t c_x = t.column("x_m"), c_y = t.column("y_m"), c_z = t.column("z_m");
  const std::size_t c_tas = t.column("tas_mps"), c_hdg = t.column("heading_deg"), c_mass = t.column("mass_kg");
  const std::size_t c_thr = t.column("throttle"), c_bank = t.column("bank_deg"), c_climb = t.column("climb_deg");
  const std::size_t c_inf = t.column("infeasible_plan");
  auto fail = [&](std::size_t row, const std::string& what) -> void {
    throw std::runtime_error(path + ": line " + std::to_string(t.line(row)) + ": " + what);
  };
  std::vector<TrajectoryRow> rows;
  rows.reserve(t.rows());
  std::map<std::string, double> last_time;
  for (std::size_t i = 0; i < t.rows(); ++i) {
    TrajectoryRow r{};
    const double step = t.number(i, c_step);
    if (step != std::floor(step) || step < 0 || step > 1e9) fail(i, "step '" + t.text(i, c_step) + "' is not a step number");
    r.step = static_cast<int>(step);
    r.time_s = t.number(i, c_time);
    r.id = t.text(i, c_id);
    if (r.id.empty()) fail(i, "the id is blank");
    r.state.x_m = static_cast<real>(t.number(i, c_x));
    r.state.y_m = static_cast<real>(t.number(i, c_y));
    r.state.z_m = static_cast<real>(t.number(i, c_z));
    r.state.tas_mps = static_cast<real>(t.number(i, c_tas));
    r.state.chi_rad = compass_deg_to_chi(static_cast<real>(t.number(i, c_hdg)));
    r.state.mass_kg = static_cast<real>(t.number(i, c_mass));
    r.control.throttle = static_cast<real>(t.number(i, c_thr));
    r.control.bank_rad = static_cast<real>(t.number(i, c_bank)) * kDegToRad;
    r.control.climb_rad = static_cast<real>(t.number(i, c_climb)) * kDegToRad;
    const std::string& inf = t.text(i, c_inf);
    if (inf != "0" && inf != "1") fail(i, "infeasible_plan is '" + inf + "', allowed: 0, 1");
    r.infeasible_plan = inf == "1";
    const auto [it, first] = last_time.emplace(r.id, r.time_s);
    if (!first) {
      if (r.time_s <= it->second) fail(i, "time " + t.text(i, c_time) + " s of " + r.id + " is not after its previous row's");
      it->second = r.time_s;
    }
    rows.push_back(std::move(r));
  }
  if (rows.empty()) throw std::runtime_error(path + ": no rows after the header");
  return rows;
}

} // namespace tma::output
