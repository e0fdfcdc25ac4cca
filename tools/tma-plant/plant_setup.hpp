#pragma once
/// @file plant_setup.hpp
/// @brief What tma-plant flies, loaded exactly as tma-sim loads it (same scenario files,
/// same solver profile for the model and the arrival entry heights, same performance table
/// order), so that a lockstep run over DDS can reproduce tma-sim bit for bit.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/airport.hpp"
#include "core/model_settings.hpp"
#include "core/performance_params.hpp"
#include "core/plant.hpp"
#include "core/scenario.hpp"
#include "core/smc_settings.hpp"

namespace tma::plant {

struct PlantSetup {
  Scenario scenario;
  Airport airport;
  ModelSettings model;          ///< the solver profile's, with the airport's TMA radius
  std::vector<PerformanceParams> perf_table;
  PlantSettings plant;          ///< the scenario's wind and plant seed
  std::string solver_name;
  SmcSettings smc;              ///< the profile's (reported; the service uses its own)
};

/// `solver_path` empty: the scenario's default profile. Throws config::ConfigError (or the
/// performance adapter's errors) naming the file.
PlantSetup load_plant_setup(const std::string& scenario_path, const std::string& solver_path,
                            const std::string& openap_dir, std::optional<std::uint64_t> plant_seed);

} // namespace tma::plant
