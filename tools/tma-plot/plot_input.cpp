#include "plot_input.hpp"

#include <filesystem>
#include <map>
#include <stdexcept>

#include "adapters/config/scenario_config.hpp"
#include "adapters/config/solver_config.hpp"
#include "adapters/performance/performance_catalog.hpp"
#include "plot_text.hpp"

namespace tma::plot {

namespace {

std::string in_run_dir(const std::string& given, const std::string& dir, const char* name) {
  return !given.empty() ? given : (std::filesystem::path(dir) / name).string();
}

}  // namespace

std::vector<Track> make_tracks(const std::vector<TrajectoryRow>& rows, const std::vector<AircraftResult>& results,
                               const std::string& trajectory_file, const std::string& results_file) {
  std::map<std::string, const AircraftResult*> by_id;
  for (const AircraftResult& a : results) by_id[a.id] = &a;
  std::vector<Track> tracks;
  std::map<std::string, std::size_t> index;
  for (const TrajectoryRow& r : rows) {
    auto it = index.find(r.id);
    if (it == index.end()) {
      const auto a = by_id.find(r.id);
      if (a == by_id.end()) {
        throw std::runtime_error(trajectory_file + ": aircraft '" + r.id + "' (step " + std::to_string(r.step) +
                                 ") is not in " + results_file + " (are both files from the same run?)");
      }
      Track t;
      t.id = r.id;
      t.type = a->second->type;
      t.role = a->second->role;
      t.outcome = a->second->outcome;
      it = index.emplace(r.id, tracks.size()).first;
      tracks.push_back(std::move(t));
    }
    tracks[it->second].rows.push_back(r);
  }
  return tracks;
}

PlotInput load_plot_input(const PlotInputPaths& paths) {
  PlotInput in;
  // The scenario reader resolves aircraft types for entry heights and masses, which the
  // pictures do not use: the built-in catalogue (A320, surrogates for the rest) will do.
  performance::PerformanceCatalog types;
  auto resolve = [&](const std::string& t) { return types.resolve(t).index; };
  auto lookup = [&](int i) -> const PerformanceParams& { return types.table().at(static_cast<std::size_t>(i)); };
  const config::ScenarioConfig sc = config::load_scenario_config(paths.scenario, ModelSettings{}, resolve, lookup);
  const std::string solver_path = !paths.solver.empty() ? paths.solver : sc.solver_path;
  const config::SolverConfig solver = solver_path.empty() ? config::SolverConfig{} : config::load_solver_config(solver_path);
  in.scenario_name = sc.scenario.name;
  in.independent = sc.independent;
  in.airport = sc.airport;
  in.aircraft = sc.scenario.aircraft;
  in.solver_name = solver.name;
  in.model = solver.model;
  in.model.tma_radius_m = sc.airport.tma_radius_m;  // as tma-sim sets it

  const std::string results = in_run_dir(paths.results, paths.run_dir, "results.json");
  const std::string trajectory = in_run_dir(paths.trajectory, paths.run_dir, "trajectory.csv");
  in.results = output::read_results_json(results);
  in.tracks = make_tracks(output::read_trajectory_csv(trajectory), in.results.result.aircraft, trajectory, results);

  in.flow = flow_streamlines(in.airport.runway(in.airport.arrival_runway).frame(), in.model.flow,
                             in.airport.tma_radius_m, StreamlineSettings{});
  for (const Point& p : in.flow.non_finite) {
    in.warnings.push_back("the flow field's heading is not a number at x " + fixed(p.x, 1) + " m, y " +
                          fixed(p.y, 1) + " m (core/flow_field.hpp); a field line stops there");
  }
  // A run drawn with other configs than it flew: say so, and which the picture uses.
  auto differs = [&](const char* what, const std::string& run_value, const std::string& config_value,
                     const std::string& config_file, const char* hint) {
    if (run_value == config_value) return;
    in.warnings.push_back(results + " names " + what + " '" + run_value + "' but " + config_file + " is '" +
                          config_value + "'; the picture uses the latter" + hint);
  };
  differs("the scenario", in.results.info.scenario, in.scenario_name, paths.scenario, "");
  differs("the airport", in.results.info.airport, in.airport.name, sc.airport_path, "");
  differs("the solver profile", in.results.info.solver, in.solver_name,
          solver_path.empty() ? std::string("the default profile") : solver_path,
          " (pass the --solver the run was given)");
  return in;
}

} // namespace tma::plot
