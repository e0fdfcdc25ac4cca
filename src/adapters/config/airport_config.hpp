#pragma once
/// @file airport_config.hpp
/// @brief Airport files (`config/airports/*.yaml`): reference point, TMA radius, runways in
/// the local frame and the runway in use per role.
#include <string>

#include "config_node.hpp"
#include "core/airport.hpp"

namespace tma::config {

Airport load_airport_config(const std::string& path);
Airport read_airport_config(ConfigNode& node);

} // namespace tma::config
