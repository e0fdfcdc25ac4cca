#include "sim_report.hpp"

#include <cmath>
#include <fstream>
#include <algorithm>
#include <iomanip>
#include <limits>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "core/angles.hpp"
#include "core/flight_quality.hpp"

namespace tma::output {

namespace {

std::ofstream open_or_throw(const std::string& path) {
  std::ofstream f(path);
  if (!f) throw std::runtime_error(path + ": cannot open for writing");
  return f;
}

nlohmann::json finite_or_null(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }

}  // namespace

void write_results_json(const std::string& path, const RunInfo& info, const SimResult& r) {
  nlohmann::json j;
  j["scenario"] = info.scenario;
  j["airport"] = info.airport;
  j["solver"] = {{"profile", info.solver}, {"backend", info.backend}, {"particles", info.particles},
                 {"iterations", info.iterations}, {"seed", info.seed}, {"dt_s", info.dt_s}};
  j["totals"] = {{"steps", r.steps_run}, {"landed", r.landed}, {"exited", r.exited}, {"failed", r.failed},
                 {"fuel_kg", r.total_fuel_kg}, {"separation_losses", r.separation_losses},
                 {"mean_solve_ms", r.mean_solve_ms}, {"max_solve_ms", r.max_solve_ms}};
  nlohmann::json list = nlohmann::json::array();
  for (const AircraftResult& a : r.aircraft) {
    nlohmann::json o;
    o["id"] = a.id;
    o["type"] = a.type;
    o["role"] = a.role == Role::Arrival ? "arrival" : "departure";
    o["outcome"] = outcome_name(a.outcome);
    if (!a.failure.empty()) o["failure"] = a.failure;
    o["entry_step"] = a.entry_step;
    if (a.role == Role::Departure) o["release_delay_steps"] = a.release_delay_steps;
    o["finish_step"] = a.finish_step;
    o["fuel_kg"] = a.fuel_kg;
    o["fuel_remaining_kg"] = a.fuel_remaining_kg;
    o["time_in_tma_s"] = a.time_in_tma_s;
    o["min_separation_m"] = finite_or_null(a.min_separation_m);
    o["min_distance_m"] = finite_or_null(a.min_distance_m);
    o["separation_losses"] = a.separation_losses;
    o["envelope_violations"] = a.envelope_violations;
    if (a.role == Role::Departure && a.outcome == Outcome::Exited) o["exit_bearing_error_deg"] = a.final_bearing_error_deg;
    const FlightQuality q = flight_quality(a.role, rows_of(r.trajectory, a.id));
    if (a.reference.reached) {
      o["reference"] = {{"time_s", a.reference.time_s}, {"fuel_kg", a.reference.fuel_kg},
                        {"turn_deg", a.reference.turn_deg}, {"end_height_m", a.reference.end_height_m}};
      o["time_ratio"] = a.time_in_tma_s / a.reference.time_s;
      o["fuel_ratio"] = a.fuel_kg / a.reference.fuel_kg;
    } else {
      o["reference"] = nullptr;  // the ideal pilot did not get there within an hour
    }
    o["quality"] = {{"total_turn_deg", q.total_turn_deg},
                    {a.role == Role::Arrival ? "height_regained_m" : "height_lost_m", q.height_reversal_m},
                    {"steady_climb_fraction", q.steady_climb_fraction}};
    list.push_back(o);
  }
  j["aircraft"] = list;
  std::ofstream f = open_or_throw(path);
  f << j.dump(2) << "\n";
}

void write_trajectory_csv(const std::string& path, const SimResult& r) {
  std::ofstream f = open_or_throw(path);
  f << "step,time_s,id,x_m,y_m,z_m,tas_mps,heading_deg,mass_kg,throttle,bank_deg,climb_deg,infeasible_plan\n";
  f << std::fixed;
  for (const TrajectoryRow& t : r.trajectory) {
    f << t.step << ',' << std::setprecision(1) << t.time_s << ',' << t.id << ',' << std::setprecision(1)
      << t.state.x_m << ',' << t.state.y_m << ',' << t.state.z_m << ',' << std::setprecision(2) << t.state.tas_mps
      << ',' << chi_to_compass_deg(t.state.chi_rad) << ',' << std::setprecision(1) << t.state.mass_kg << ','
      << std::setprecision(3) << t.control.throttle << ',' << std::setprecision(2) << t.control.bank_rad * kRadToDeg
      << ',' << t.control.climb_rad * kRadToDeg << ',' << (t.infeasible_plan ? 1 : 0) << '\n';
  }
}

void print_summary(std::ostream& out, const RunInfo& info, const SimResult& r) {
  out << "scenario " << info.scenario << " at " << info.airport << ", solver " << info.solver << " ("
      << info.backend << ", L=" << info.particles << ", J_max=" << info.iterations << ", seed " << info.seed << ")\n";
  out << std::left << std::setw(10) << "id" << std::setw(6) << "type" << std::setw(10) << "role" << std::setw(10)
      << "outcome" << std::right << std::setw(8) << "entry" << std::setw(10) << "time_s" << std::setw(10) << "fuel_kg"
      << std::setw(12) << "min_sep_nm" << std::setw(8) << "losses" << std::setw(10) << "brg_err" << std::setw(9)
      << "turn_deg" << std::setw(8) << "rev_m" << std::setw(8) << "steady" << std::setw(8) << "t/ref" << std::setw(8)
      << "f/ref" << "\n";
  out << std::fixed;
  for (const AircraftResult& a : r.aircraft) {
    out << std::left << std::setw(10) << a.id << std::setw(6) << a.type << std::setw(10)
        << (a.role == Role::Arrival ? "arrival" : "departure") << std::setw(10) << outcome_name(a.outcome) << std::right
        << std::setw(8) << a.entry_step << std::setw(10) << std::setprecision(0) << a.time_in_tma_s << std::setw(10)
        << std::setprecision(1) << a.fuel_kg << std::setw(12);
    if (std::isfinite(a.min_separation_m)) out << std::setprecision(2) << a.min_separation_m / kNmToM;
    else out << "-";
    out << std::setw(8) << a.separation_losses << std::setw(10);
    if (a.role == Role::Departure && a.outcome == Outcome::Exited) out << std::setprecision(1) << a.final_bearing_error_deg;
    else out << "-";
    const FlightQuality q = flight_quality(a.role, rows_of(r.trajectory, a.id));
    out << std::setw(9) << std::setprecision(0) << q.total_turn_deg << std::setw(8) << q.height_reversal_m << std::setw(7)
        << std::setprecision(0) << 100.0 * q.steady_climb_fraction << "%";
    if (a.reference.reached && a.outcome != Outcome::Failed) {
      out << std::setw(8) << std::setprecision(2) << a.time_in_tma_s / a.reference.time_s << std::setw(8)
          << a.fuel_kg / a.reference.fuel_kg;
    } else {
      out << std::setw(8) << "-" << std::setw(8) << "-";
    }
    if (!a.failure.empty()) out << "  (" << a.failure << ")";
    if (a.release_delay_steps > 0) out << "  (held " << a.release_delay_steps << " steps for traffic)";
    out << "\n";
  }
  double min_sep = std::numeric_limits<double>::infinity();
  for (const AircraftResult& a : r.aircraft) min_sep = std::min(min_sep, a.min_separation_m);
  out << "total: " << r.landed << " landed, " << r.exited << " exited, " << r.failed << " failed; fuel "
      << std::setprecision(1) << r.total_fuel_kg << " kg; separation losses " << r.separation_losses
      << "; minimum separation ";
  if (std::isfinite(min_sep)) out << std::setprecision(2) << min_sep / kNmToM << " NM";
  else out << "never within 1,000 ft vertically";
  out << "; solve " << std::setprecision(1) << r.mean_solve_ms << " ms mean, " << r.max_solve_ms << " ms max over "
      << r.steps_run << " steps\n";
}

} // namespace tma::output
