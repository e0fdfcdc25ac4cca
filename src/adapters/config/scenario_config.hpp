#pragma once
/// @file scenario_config.hpp
/// @brief Scenario files (`config/scenarios/*.yaml`): the airport, the default solver
/// profile, the wind, and who enters when and where.
#include <functional>
#include <string>
#include <vector>

#include "config_node.hpp"
#include "core/airport.hpp"
#include "core/closed_loop.hpp"
#include "core/model_settings.hpp"
#include "core/performance_params.hpp"
#include "core/scenario.hpp"
#include "core/wind_settings.hpp"

namespace tma::config {

/// Maps an ICAO type to an index of the performance table (and may grow the table).
using TypeResolver = std::function<int(const std::string& icao_type)>;
/// Reads the performance table entry of an index.
using PerformanceLookup = std::function<const PerformanceParams&(int index)>;

struct ScenarioConfig {
  Scenario scenario;
  Airport airport;
  std::string airport_path;
  std::string solver_path;      ///< default profile, resolved relative to the scenario file
  bool independent = false;     ///< simulate each aircraft alone (the report's single sets)
  WindSettings wind;            ///< model and plant wind
  std::uint64_t plant_seed = 2;
};

/// Reads a scenario. `model` supplies the glide angle used for arrival entry heights.
ScenarioConfig load_scenario_config(const std::string& path, const ModelSettings& model,
                                    const TypeResolver& resolve, const PerformanceLookup& perf);

} // namespace tma::config
