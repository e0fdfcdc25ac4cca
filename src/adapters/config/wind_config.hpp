#pragma once
/// @file wind_config.hpp
/// @brief The `wind:` block of a scenario (or a wind file of tma-wind): kind, the
/// correlated field's parameters and grid, and the nominal (forecast) wind.
#include <string>

#include "config_node.hpp"
#include "core/wind_settings.hpp"

namespace tma::config {

/// Reads a `wind:` mapping; absent keys keep the SPEC defaults; validated.
WindSettings read_wind_settings(ConfigNode node);
/// Reads a whole file whose top level is the wind mapping.
WindSettings load_wind_settings(const std::string& path);

} // namespace tma::config
