#include "sim_run.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <filesystem>
#include <iomanip>
#include <memory>
#include <stdexcept>

#include "adapters/config/scenario_config.hpp"
#include "adapters/config/solver_config.hpp"
#include "adapters/output/sim_report.hpp"
#include "adapters/performance/performance_catalog.hpp"
#include "gpu/backend_factory.hpp"

namespace tma::sim {

config::SolverConfig solver_config(const SimOptions& o, const std::string& scenario_default) {
  const std::string path = !o.solver_path.empty() ? o.solver_path : scenario_default;
  config::SolverConfig s = path.empty() ? config::SolverConfig{} : config::load_solver_config(path);
  config::apply_solver_overrides(o.solver, s);
  return s;
}

namespace {

std::unique_ptr<RolloutBackend> make_backend(const config::SolverConfig& s, std::string* chosen) {
  BackendChoice c = tma::make_backend(config::backend_request(s));
  if (!c.backend) throw std::runtime_error(c.reason);
  if (chosen != nullptr) {
    if (*chosen != c.name) spdlog::info("backend {}: {}", c.name, c.reason);
    *chosen = c.name;
  }
  return std::move(c.backend);
}

/// Merges the result of one independent run into the total.
void merge(SimResult& total, SimResult&& part) {
  for (AircraftResult& a : part.aircraft) total.aircraft.push_back(std::move(a));
  for (TrajectoryRow& t : part.trajectory) total.trajectory.push_back(std::move(t));
  for (const StepLog& l : part.steps) total.steps.push_back(l);
  total.steps_run = std::max(total.steps_run, part.steps_run);
  total.separation_losses += part.separation_losses;
  total.total_fuel_kg += part.total_fuel_kg;
  total.landed += part.landed;
  total.exited += part.exited;
  total.failed += part.failed;
  total.max_solve_ms = std::max(total.max_solve_ms, part.max_solve_ms);
}

}  // namespace

namespace {

/// The configs of a run and the aircraft types they name.
struct LoadedRun {
  std::unique_ptr<performance::PerformanceCatalog> types;
  config::ScenarioConfig scenario;
  config::SolverConfig solver;
};

LoadedRun load_run(const SimOptions& o) {
  LoadedRun run;
  run.types = std::make_unique<performance::PerformanceCatalog>(o.openap_dir);
  performance::PerformanceCatalog& types = *run.types;
  auto resolve = [&](const std::string& t) {
    const performance::TypeResolution r = types.resolve(t);
    if (r.surrogate) spdlog::warn("{}", r.note());
    else if (r.partial_data) spdlog::info("{}", r.note());
    return r.index;
  };
  auto lookup = [&](int i) -> const PerformanceParams& { return types.table().at(static_cast<std::size_t>(i)); };
  // The scenario names its default solver profile; the profile's glide angle sets arrival
  // entry heights, so the scenario is read again with the profile's model.
  const config::ScenarioConfig first = config::load_scenario_config(o.scenario_path, ModelSettings{}, resolve, lookup);
  run.solver = solver_config(o, first.solver_path);
  run.scenario = config::load_scenario_config(o.scenario_path, run.solver.model, resolve, lookup);
  std::vector<ScenarioAircraft>& aircraft = run.scenario.scenario.aircraft;
  if (o.first_aircraft) {
    if (*o.first_aircraft < 1) throw std::invalid_argument("first_aircraft must be at least 1");
    if (static_cast<std::size_t>(*o.first_aircraft) < aircraft.size()) aircraft.resize(static_cast<std::size_t>(*o.first_aircraft));
  }
  return run;
}

/// Each aircraft's reference flight from its entry state (core/reference_flight.hpp).
void attach_references(SimResult& result, const Scenario& scenario, const ModelSettings& model,
                       const std::vector<PerformanceParams>& perf, const RunwayFrame& arrival_rwy) {
  for (AircraftResult& a : result.aircraft) {
    const auto it = std::find_if(scenario.aircraft.begin(), scenario.aircraft.end(),
                                 [&](const ScenarioAircraft& s) { return s.id == a.id; });
    if (it == scenario.aircraft.end()) continue;
    const PerformanceParams& p = perf.at(static_cast<std::size_t>(it->perf_index));
    a.reference = it->role == Role::Arrival
                      ? arrival_reference(p, model, arrival_rwy, it->initial)
                      : departure_reference(p, model, it->initial, it->desired_bearing_rad, it->target_alt_m,
                                            it->target_tas_mps);
  }
}

SimResult simulate_loaded(const SimOptions& o, const LoadedRun& run_cfg, std::ostream* progress,
                          std::string* backend_name) {
  const performance::PerformanceCatalog& types = *run_cfg.types;
  const config::SolverConfig& solver = run_cfg.solver;
  const config::ScenarioConfig& sc = run_cfg.scenario;
  ModelSettings model = solver.model;
  model.tma_radius_m = sc.airport.tma_radius_m;
  PlantSettings plant;
  plant.wind = sc.wind;
  plant.seed = o.plant_seed ? *o.plant_seed : sc.plant_seed;
  const RunwayFrame arrival_rwy = sc.airport.runway(sc.airport.arrival_runway).frame();

  std::vector<Scenario> runs;
  if (sc.independent) {
    for (const ScenarioAircraft& a : sc.scenario.aircraft) {
      Scenario one = sc.scenario;
      one.name = sc.scenario.name + "/" + a.id;
      one.aircraft = {a};
      runs.push_back(one);
    }
  } else {
    runs.push_back(sc.scenario);
  }
  SimResult total;
  double solve_sum = 0;
  std::size_t solve_count = 0;
  for (const Scenario& run : runs) {
    MpcController controller(model, solver.smc, types.table(), arrival_rwy, sc.wind, make_backend(solver, backend_name));
    controller.set_sequencing(solver.sequencing);
    auto on_step = [&](const StepLog& l) {
      if (o.on_step) o.on_step(l);
      if (progress == nullptr) return;
      *progress << run.name << " step " << std::setw(4) << l.step << "  active " << std::setw(2) << l.active
                << "  iterations " << std::setw(3) << l.iterations << "  solve " << std::fixed << std::setprecision(1)
                << std::setw(8) << l.solve_ms << " ms  infeasible " << l.infeasible << "  losses "
                << l.separation_losses << "\n";
    };
    SimResult r = run_closed_loop(sc.airport, run, controller, types.table(), plant, on_step);
    solve_sum += r.mean_solve_ms * static_cast<double>(r.steps.size());
    solve_count += r.steps.size();
    merge(total, std::move(r));
  }
  total.mean_solve_ms = solve_count == 0 ? 0.0 : solve_sum / static_cast<double>(solve_count);
  attach_references(total, sc.scenario, model, types.table(), arrival_rwy);
  return total;
}

}  // namespace

SimResult simulate(const SimOptions& o, std::ostream* progress, std::string* backend_name) {
  return simulate_loaded(o, load_run(o), progress, backend_name);
}

int run_sim(const SimOptions& o, std::ostream& out) {
  const LoadedRun run = load_run(o);
  const config::ScenarioConfig& sc = run.scenario;
  const config::SolverConfig& solver = run.solver;
  std::string backend;
  const SimResult r = simulate_loaded(o, run, o.quiet ? nullptr : &out, &backend);
  output::RunInfo info;
  info.scenario = sc.scenario.name;
  info.airport = sc.airport.name;
  info.solver = solver.name;
  info.backend = backend;
  info.particles = solver.smc.particles;
  info.iterations = solver.smc.iterations;
  info.seed = solver.smc.seed;
  info.dt_s = solver.model.dt_s;
  if (o.write_files) {
    std::filesystem::create_directories(o.out_dir);
    const std::string json = (std::filesystem::path(o.out_dir) / "results.json").string();
    const std::string csv = (std::filesystem::path(o.out_dir) / "trajectory.csv").string();
    output::write_results_json(json, info, r);
    output::write_trajectory_csv(csv, r);
    out << "wrote " << json << " and " << csv << "\n";
  }
  output::print_summary(out, info, r);
  return (r.failed == 0 && r.separation_losses == 0) ? 0 : 1;
}

} // namespace tma::sim
