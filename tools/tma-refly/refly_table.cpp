#include "refly_table.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "core/angles.hpp"
#include "core/flight_quality.hpp"

namespace tma::refly {
namespace {

double recorded_turn_deg(const traffic::Track& t) {
  double turn = 0;
  for (std::size_t k = 1; k < t.points.size(); ++k) {
    const double a = t.points[k - 1].track_chi_rad, b = t.points[k].track_chi_rad;
    if (traffic::is_known(a) && traffic::is_known(b)) turn += std::fabs(wrap_pi(static_cast<real>(b - a)));
  }
  return turn * kRadToDeg;
}

std::string outcome_of(const AircraftResult& a, int window_steps) {
  std::string o;
  switch (a.outcome) {
    case Outcome::Landed:
    case Outcome::Exited:
      o = outcome_name(a.outcome);
      if (a.finish_step > window_steps) o += " after the window's end";
      break;
    case Outcome::Failed:
      o = a.failure == "still flying at max_steps" ? "not finished" : "failed: " + a.failure;
      break;
    case Outcome::NotEntered: o = "failed: never released"; break;
    case Outcome::Flying: o = "not finished"; break;
  }
  if (a.separation_losses > 0) o += " + lost separation";
  return o;
}

std::string where_fuel_went(const ReflyRow& r) {
  std::ostringstream w;
  w << std::fixed << std::setprecision(0);
  const char* sep = "";
  if (r.sim_time_s > 1.1 * r.recorded_time_s) {
    w << sep << "longer in the TMA (" << r.sim_time_s << " s against " << r.recorded_time_s << " s)";
    sep = "; ";
  }
  if (r.sim_turn_deg > r.recorded_turn_deg + 90) {
    w << sep << "turned " << r.sim_turn_deg << " deg against " << r.recorded_turn_deg << " deg"
      << (r.sim_turn_deg > r.recorded_turn_deg + 300 ? " (a loop)" : "");
    sep = "; ";
  }
  if (r.role == "departure" && r.sim_end_z_m > r.recorded_end_z_m + 300) {
    w << sep << "left " << r.sim_end_z_m - r.recorded_end_z_m << " m higher than recorded";
    sep = "; ";
  }
  if (r.level_share > 0.4) {
    w << sep << "level for " << 100 * r.level_share << " % of its steps";
    sep = "; ";
  }
  if (r.release_delay_s > 0) {
    w << sep << "held " << r.release_delay_s << " s before release";
    sep = "; ";
  }
  if (!r.finished_in_window) {
    w << sep << "did not finish by the window's end";
    sep = "; ";
  }
  if (w.str().empty()) w << "same time and path: burn rate (thrust, height, speed)";
  return w.str();
}

std::string num(double v, int precision) { return table_number(v, precision); }

} // namespace

std::string table_number(double v, int precision) {
  if (!std::isfinite(v)) return "";
  std::ostringstream s;
  s << std::fixed << std::setprecision(precision) << v;
  return s.str();
}

double saving_pct(double fs_kg, double mean_kg) {
  return mean_kg > 0 ? 100.0 * (1.0 - fs_kg / mean_kg) : std::numeric_limits<double>::quiet_NaN();
}

ReflyTotals sum_rows(const std::vector<ReflyRow>& rows) {
  ReflyTotals t;
  for (const ReflyRow& r : rows) {
    ++t.flights;
    if (!r.simulated) {
      ++t.not_flown;
      continue;
    }
    ++t.simulated;
    t.fs_kg += r.fs_kg;
    t.f1_kg += r.f1_kg;
    t.f2_kg += r.f2_kg;
    t.mean_kg += r.mean_kg;
    const bool landed = r.outcome.rfind("landed", 0) == 0, exited = r.outcome.rfind("exited", 0) == 0;
    if ((landed || exited) && !r.finished_in_window) ++t.finished_after_window;
    else if (landed) ++t.landed;
    else if (exited) ++t.exited;
    else if (r.outcome.rfind("not finished", 0) == 0) ++t.not_finished;
    else ++t.failed;
    t.lost_separation += r.separation_loss_steps > 0;
  }
  t.saving_pct = saving_pct(t.fs_kg, t.mean_kg);
  t.co2_fs_kg = kCo2PerFuel * t.fs_kg;
  t.co2_mean_kg = kCo2PerFuel * t.mean_kg;
  t.co2_saved_kg = t.co2_mean_kg - t.co2_fs_kg;
  return t;
}

ReflyTable make_refly_table(const ReflyScenario& s, const SimResult& sim, const std::vector<RecordedFuel>& recorded) {
  if (recorded.size() != s.flights.size()) throw std::invalid_argument("refly table: one recorded estimate per flight");
  ReflyTable table;
  for (std::size_t i = 0; i < s.flights.size(); ++i) {
    const ReflyFlight& f = s.flights[i];
    const ScenarioAircraft& a = s.scenario.aircraft[i];
    const auto it = std::find_if(sim.aircraft.begin(), sim.aircraft.end(),
                                 [&](const AircraftResult& r) { return r.id == a.id; });
    if (it == sim.aircraft.end()) throw std::runtime_error("refly table: no simulated result for " + a.id);
    ReflyRow r;
    r.id = f.flight_id;
    r.type = f.icao_type.empty() ? "-" : f.icao_type;
    r.model = f.model_type + (f.surrogate ? "*" : "");
    r.role = f.role == Role::Arrival ? "arrival" : "departure";
    r.start = to_string(f.start);
    r.simulated = true;
    r.outcome = outcome_of(*it, s.window_steps);
    r.finished_in_window = (it->outcome == Outcome::Landed || it->outcome == Outcome::Exited) &&
                           it->finish_step <= s.window_steps;
    r.separation_loss_steps = it->separation_losses;
    r.fs_kg = it->fuel_kg;
    r.f1_kg = recorded[i].f1_kg;
    r.f2_kg = recorded[i].f2_kg;
    r.mean_kg = 0.5 * (r.f1_kg + r.f2_kg);
    r.saving_pct = saving_pct(r.fs_kg, r.mean_kg);
    r.sim_time_s = it->time_in_tma_s;
    r.recorded_time_s = f.recorded_duration_s;
    r.release_delay_s = it->release_delay_steps * s.dt_s;
    const std::vector<TrajectoryRow> rows = rows_of(sim.trajectory, a.id);
    r.sim_turn_deg = flight_quality(a.role, rows).total_turn_deg;
    r.recorded_turn_deg = recorded_turn_deg(f.recorded);
    if (!rows.empty()) {
      r.sim_end_z_m = rows.back().state.z_m;
      r.sim_end_tas_mps = rows.back().state.tas_mps;
    }
    if (!f.recorded.points.empty()) {
      r.recorded_end_z_m = f.recorded.points.back().z_m;
      const traffic::TrackPoint& e = f.recorded.points.back();
      r.recorded_end_tas_mps = traffic::is_known(e.tas_mps) ? e.tas_mps : e.ground_speed_mps;
    }
    int level = 0;
    for (const TrajectoryRow& t : rows) level += std::fabs(t.control.climb_rad) < 0.5f * kDegToRad;
    r.level_share = rows.empty() ? 0.0 : static_cast<double>(level) / static_cast<double>(rows.size());
    r.recorded_skipped_steps = recorded[i].skipped_steps;
    if (!(r.saving_pct >= 0)) r.where = where_fuel_went(r);
    if (r.recorded_skipped_steps > 0) {
      // Whatever the saving: F_1 and F_2 miss part of the passage F_s flies.
      r.where += std::string(r.where.empty() ? "" : "; ") + "the recorded estimates skipped " +
                 std::to_string(r.recorded_skipped_steps) + " step(s) (a recording gap over 300 s or a bad value): " +
                 "F_1 and F_2 are too low";
    }
    table.rows.push_back(r);
  }
  for (const SkippedPassage& k : s.skipped) {
    ReflyRow r;
    r.id = k.flight_id;
    r.type = k.icao_type.empty() ? "-" : k.icao_type;
    r.outcome = "not flown: " + k.reason;
    r.saving_pct = std::numeric_limits<double>::quiet_NaN();
    table.rows.push_back(r);
  }
  table.totals = sum_rows(table.rows);
  return table;
}

void write_table_csv(const std::string& path, const ReflyTable& t) {
  std::ofstream out(path);
  if (!out) throw std::runtime_error(path + ": cannot write");
  out << "id,type,model,role,start,outcome,finished_in_window,separation_loss_steps,fs_kg,f1_kg,f2_kg,mean_f1_f2_kg,"
         "saving_pct,sim_time_s,recorded_time_s,sim_turn_deg,recorded_turn_deg,release_delay_s,level_share,"
         "sim_end_z_m,recorded_end_z_m,sim_end_tas_mps,recorded_end_tas_mps,recorded_skipped_steps,where\n";
  auto q = [](const std::string& s) { return "\"" + s + "\""; };
  for (const ReflyRow& r : t.rows) {
    out << q(r.id) << ',' << r.type << ',' << r.model << ',' << r.role << ',' << q(r.start) << ',' << q(r.outcome)
        << ',' << (r.finished_in_window ? 1 : 0) << ',' << r.separation_loss_steps << ',';
    if (r.simulated) {
      out << num(r.fs_kg, 3) << ',' << num(r.f1_kg, 3) << ',' << num(r.f2_kg, 3) << ',' << num(r.mean_kg, 3) << ','
          << num(r.saving_pct, 3) << ',' << num(r.sim_time_s, 0) << ',' << num(r.recorded_time_s, 0) << ','
          << num(r.sim_turn_deg, 1) << ',' << num(r.recorded_turn_deg, 1) << ',' << num(r.release_delay_s, 0) << ','
          << num(r.level_share, 3) << ',' << num(r.sim_end_z_m, 0) << ',' << num(r.recorded_end_z_m, 0) << ','
          << num(r.sim_end_tas_mps, 1) << ',' << num(r.recorded_end_tas_mps, 1) << ',' << r.recorded_skipped_steps;
    } else {
      out << ",,,,,,,,,,,,,,,";
    }
    out << ',' << q(r.where) << '\n';
  }
  const ReflyTotals& s = t.totals;
  out << "\"total\",,,,,\"" << s.simulated << " flown of " << s.flights << "\",,," << num(s.fs_kg, 3) << ','
      << num(s.f1_kg, 3) << ',' << num(s.f2_kg, 3) << ',' << num(s.mean_kg, 3) << ',' << num(s.saving_pct, 3)
      << ",,,,,,,,,,,,\n";
}

void write_table_markdown(std::ostream& out, const ReflyTable& t) {
  out << "| flight | type | model | role | start | outcome | F_s kg | F_1 kg | F_2 kg | mean kg | saving % | "
         "time s (sim / rec) | turn deg (sim / rec) | end height m (sim / rec) | where the fuel went |\n";
  out << "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const ReflyRow& r : t.rows) {
    out << "| " << r.id << " | " << r.type << " | " << r.model << " | " << r.role << " | " << r.start << " | "
        << r.outcome << " | ";
    if (r.simulated) {
      out << num(r.fs_kg, 1) << " | " << num(r.f1_kg, 1) << " | " << num(r.f2_kg, 1) << " | " << num(r.mean_kg, 1)
          << " | " << num(r.saving_pct, 1) << " | " << num(r.sim_time_s, 0) << " / " << num(r.recorded_time_s, 0)
          << " | " << num(r.sim_turn_deg, 0) << " / " << num(r.recorded_turn_deg, 0) << " | " << num(r.sim_end_z_m, 0)
          << " / " << num(r.recorded_end_z_m, 0) << " | " << r.where << " |\n";
    } else {
      out << " |  |  |  |  |  |  |  | " << r.where << " |\n";
    }
  }
  const ReflyTotals& s = t.totals;
  out << "| **total** | | | | | " << s.simulated << " flown of " << s.flights << " | **" << num(s.fs_kg, 1) << "** | "
      << num(s.f1_kg, 1) << " | " << num(s.f2_kg, 1) << " | **" << num(s.mean_kg, 1) << "** | **"
      << num(s.saving_pct, 1) << "** | | | | |\n\n";
  out << "Outcomes: " << s.landed << " landed and " << s.exited << " exited by the window's end, "
      << s.finished_after_window << " finished after it, " << s.not_finished << " not finished, " << s.failed
      << " failed, " << s.lost_separation << " lost separation, " << s.not_flown << " not flown.\n\n";
  out << "CO2 (" << kCo2PerFuel << " kg per kg of fuel): simulated " << num(s.co2_fs_kg, 0) << " kg, recorded (mean of "
      << "F_1 and F_2) " << num(s.co2_mean_kg, 0) << " kg, saved " << num(s.co2_saved_kg, 0) << " kg.\n";
}

} // namespace tma::refly
