#include "refly_run.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <stdexcept>

#include "adapters/config/airport_config.hpp"
#include "adapters/output/sim_report.hpp"
#include "adapters/performance/performance_catalog.hpp"
#include "adapters/refly/scenario_yaml.hpp"
#include "adapters/traffic/core_conversion.hpp"
#include "adapters/traffic/recorded_traffic.hpp"
#include "adapters/traffic/utc_time.hpp"
#include "core/fuel_estimate_1.hpp"
#include "core/fuel_estimate_2.hpp"
#include "sim_run.hpp"

namespace tma::refly {
namespace {

sim::SimOptions sim_options(const ReflyOptions& o, const std::string& scenario_path) {
  sim::SimOptions s;
  s.scenario_path = scenario_path;
  s.solver_path = o.solver_path;
  s.openap_dir = o.openap_dir;
  s.out_dir = o.out_dir;
  s.solver = o.solver;
  s.plant_seed = o.plant_seed;
  s.write_files = false;
  s.on_step = o.on_step;
  return s;
}

} // namespace

ReflyInput load_refly_input(const ReflyOptions& o) {
  ReflyInput in;
  in.airport = config::load_airport_config(o.airport_path);
  if (o.radius_km) in.airport.tma_radius_m = static_cast<real>(*o.radius_km * 1000.0);
  traffic::DatasetSpec dataset = o.dataset;
  if (dataset.airport_icao.empty()) dataset.airport_icao = in.airport.name;
  in.traffic = traffic::load_recorded_traffic(dataset, in.airport, o.cleaning);
  return in;
}

ReflyRun run_refly(const ReflyOptions& o, std::ostream* progress) { return run_refly(o, load_refly_input(o), progress); }

ReflyRun run_refly(const ReflyOptions& o, const ReflyInput& input, std::ostream* progress) {
  ReflyRun run;
  const Airport& airport = input.airport;
  const traffic::RecordedTraffic& traffic = input.traffic;

  const std::string scenario_path = (std::filesystem::path(o.out_dir) / "scenario.yaml").string();
  const sim::SimOptions so = sim_options(o, scenario_path);
  const config::SolverConfig solver = sim::solver_config(so, {});
  ModelSettings model = solver.model;
  model.tma_radius_m = airport.tma_radius_m;

  performance::PerformanceCatalog catalog(o.openap_dir);
  ReflySettings rs;
  rs.from_s = o.from_s;
  rs.to_s = o.to_s;
  rs.grace_steps = static_cast<int>(std::ceil(o.grace_s / model.dt_s));
  rs.arrival_runway = o.arrival_runway;
  rs.departure_runway = o.departure_runway;
  rs.recorded_to_gate = !o.whole_passage;
  rs.departure_targets_from_data = !o.spec_departure_targets;
  run.scenario = build_refly_scenario(traffic.passages, airport, catalog, model, rs);
  if (run.scenario.scenario.aircraft.empty()) {
    throw std::runtime_error("no flight to fly in the TMA of " + airport.name + " between " +
                             traffic::format_iso8601_utc(o.from_s) + " and " + traffic::format_iso8601_utc(o.to_s) +
                             " (" + std::to_string(run.scenario.passages_in_window) + " passages active, " +
                             std::to_string(run.scenario.skipped.size()) + " not flown)");
  }

  std::filesystem::create_directories(o.out_dir);
  write_airport_yaml((std::filesystem::path(o.out_dir) / "airport.yaml").string(), run.scenario.airport);
  const std::string solver_file =
      o.solver_path.empty() ? std::string() : std::filesystem::absolute(o.solver_path).lexically_normal().string();
  write_scenario_yaml(scenario_path, run.scenario, "airport.yaml", solver_file, o.wind_yaml,
                      o.plant_seed.value_or(2));
  run.scenario_yaml = scenario_path;

  run.sim = sim::simulate(so, progress, &run.backend);

  std::vector<RecordedFuel> recorded;
  for (std::size_t i = 0; i < run.scenario.flights.size(); ++i) {
    const ReflyFlight& f = run.scenario.flights[i];
    const PerformanceParams& perf =
        catalog.table().at(static_cast<std::size_t>(run.scenario.scenario.aircraft[i].perf_index));
    const std::vector<RecordedSample> samples = traffic::to_recorded_samples(f.recorded);
    const real m = static_cast<real>(f.mass_kg);
    const FuelEstimate e1 = fuel_estimate_1(perf, samples, m), e2 = fuel_estimate_2(perf, samples, m);
    recorded.push_back({e1.fuel_kg, e2.fuel_kg, std::max(e1.rejected_steps, e2.rejected_steps)});
  }
  run.table = make_refly_table(run.scenario, run.sim, recorded);
  return run;
}

void write_refly_files(const ReflyOptions& o, const ReflyRun& run) {
  const ReflyScenario& s = run.scenario;
  const std::filesystem::path dir(o.out_dir);
  const config::SolverConfig solver = sim::solver_config(sim_options(o, run.scenario_yaml), {});
  output::RunInfo info;
  info.scenario = s.scenario.name;
  info.airport = s.airport.name;
  info.solver = solver.name;
  info.backend = run.backend;
  info.particles = solver.smc.particles;
  info.iterations = solver.smc.iterations;
  info.seed = solver.smc.seed;
  info.dt_s = solver.model.dt_s;
  output::write_results_json((dir / "results.json").string(), info, run.sim);
  output::write_trajectory_csv((dir / "trajectory.csv").string(), run.sim);
  write_table_csv((dir / "table.csv").string(), run.table);
  {
    std::ofstream md(dir / "table.md");
    if (!md) throw std::runtime_error((dir / "table.md").string() + ": cannot write");
    md << "# " << s.airport.name << " " << traffic::format_iso8601_utc(s.from_s) << " to "
       << traffic::format_iso8601_utc(s.to_s) << "\n\n";
    md << "Arrival runway " << s.airport.arrival_runway << " (" << s.arrival_runway_why << "), departure runway "
       << s.airport.departure_runway << " (" << s.departure_runway_why << "); TMA " << s.airport.tma_radius_m / 1000
       << " km; solver " << solver.name << " (L " << solver.smc.particles << ", J_max " << solver.smc.iterations
       << ", backend " << run.backend << "); F_s simulated, F_1 and F_2 the report's estimates on the recorded "
       << "segment (" << (o.whole_passage ? "the whole passage" : "arrivals to the landing gate") << "); departures aim at "
       << (o.spec_departure_targets ? "SPEC's 10,000 m and 128.6 m/s" : "their recorded exit height and speed")
       << ".\n\n";
    write_table_markdown(md, run.table);
  }
}

int run_refly_tool(const ReflyOptions& o, std::ostream& out, std::ostream* progress, ReflyRun* run_out) {
  ReflyRun local;
  ReflyRun& run = run_out != nullptr ? *run_out : local;
  run = run_refly(o, progress);
  write_refly_files(o, run);
  const ReflyScenario& s = run.scenario;
  const std::filesystem::path dir(o.out_dir);

  out << s.airport.name << " " << traffic::format_iso8601_utc(s.from_s) << " to " << traffic::format_iso8601_utc(s.to_s)
      << ": " << s.passages_in_window << " flights active in the " << s.airport.tma_radius_m / 1000 << " km TMA, "
      << s.flights.size() << " flown, " << s.skipped.size() << " not flown\n";
  out << "arrival runway " << s.airport.arrival_runway << " (" << s.arrival_runway_why << "); departure runway "
      << s.airport.departure_runway << " (" << s.departure_runway_why << ")\n";
  out << "runway use in the window: arrivals";
  for (const auto& [end, n] : s.runway_use.arrivals) out << " " << end << " " << n;
  out << ", unmatched " << s.runway_use.arrivals_unmatched << "; departures";
  for (const auto& [end, n] : s.runway_use.departures) out << " " << end << " " << n;
  out << ", unmatched " << s.runway_use.departures_unmatched << "\n";
  for (const ReflyFlight& f : s.flights) {
    if (f.surrogate) out << "type " << f.icao_type << " of " << f.flight_id << ": " << f.model << "\n";
  }
  out << "backend " << run.backend << ", " << run.sim.steps_run << " steps (window " << s.window_steps << ", grace "
      << s.scenario.max_steps - s.window_steps << "), mean solve " << run.sim.mean_solve_ms << " ms, max "
      << run.sim.max_solve_ms << " ms\n\n";
  write_table_markdown(out, run.table);
  out << "\nwrote " << (dir / "table.csv").string() << ", " << (dir / "table.md").string() << ", "
      << run.scenario_yaml << " (tma-sim / tma-plot: " << (dir / "airport.yaml").string() << "), "
      << (dir / "results.json").string() << ", " << (dir / "trajectory.csv").string() << "\n";
  const ReflyTotals& t = run.table.totals;
  return (t.finished_after_window + t.not_finished + t.failed + t.lost_separation + t.not_flown) == 0 ? 0 : 1;
}

} // namespace tma::refly
