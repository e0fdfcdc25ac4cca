#include "plant_setup.hpp"

#include <spdlog/spdlog.h>

#include "adapters/config/scenario_config.hpp"
#include "adapters/config/solver_config.hpp"
#include "adapters/performance/performance_catalog.hpp"

namespace tma::plant {

PlantSetup load_plant_setup(const std::string& scenario_path, const std::string& solver_path,
                            const std::string& openap_dir, std::optional<std::uint64_t> plant_seed) {
  performance::PerformanceCatalog types(openap_dir);
  auto resolve = [&](const std::string& t) {
    const performance::TypeResolution r = types.resolve(t);
    if (r.surrogate) spdlog::warn("{}", r.note());
    else if (r.partial_data) spdlog::info("{}", r.note());
    return r.index;
  };
  auto lookup = [&](int i) -> const PerformanceParams& { return types.table().at(static_cast<std::size_t>(i)); };
  // As tma-sim: the profile's glide angle sets arrival entry heights, so the scenario is read
  // once for its default profile and again with that profile's model.
  const config::ScenarioConfig first = config::load_scenario_config(scenario_path, ModelSettings{}, resolve, lookup);
  const std::string profile = solver_path.empty() ? first.solver_path : solver_path;
  const config::SolverConfig solver = profile.empty() ? config::SolverConfig{} : config::load_solver_config(profile);
  const config::ScenarioConfig sc = config::load_scenario_config(scenario_path, solver.model, resolve, lookup);
  if (sc.independent) {
    throw std::runtime_error(scenario_path + ": an 'independent' scenario (each aircraft alone) is for tma-sim; "
                             "tma-plant flies all aircraft together");
  }
  PlantSetup s;
  s.scenario = sc.scenario;
  s.airport = sc.airport;
  s.model = solver.model;
  s.model.tma_radius_m = sc.airport.tma_radius_m;
  s.perf_table = types.table();
  s.plant.wind = sc.wind;
  s.plant.seed = plant_seed ? *plant_seed : sc.plant_seed;
  s.solver_name = solver.name;
  s.smc = solver.smc;
  return s;
}

} // namespace tma::plant
