#pragma once
/// @file scenario_yaml.hpp
/// @brief A re-flown window as files tma-sim and tma-plot read: the airport (its runways in
/// use as chosen) and the scenario (every aircraft with its entry step and explicit initial
/// state; departures with their runway start written out too, so the file needs no model).
#include <cstdint>
#include <string>

#include "core/airport.hpp"
#include "refly_scenario.hpp"

namespace tma::refly {

/// config/airports/*.yaml format. Throws std::runtime_error naming the file it cannot write.
void write_airport_yaml(const std::string& path, const Airport& airport);

/// config/scenarios/*.yaml format: `airport` and `solver` are written as given (relative to
/// the scenario file, or absolute); `wind_yaml` is the wind block's flow text, e.g.
/// "{kind: correlated}". Throws std::runtime_error naming the file it cannot write.
void write_scenario_yaml(const std::string& path, const ReflyScenario& scenario, const std::string& airport_file,
                         const std::string& solver_file, const std::string& wind_yaml, std::uint64_t plant_seed);

} // namespace tma::refly
