#pragma once
/// @file solver_cli.hpp
/// @brief The solver overrides on a tool's command line (tma-sim, tma-refly and, through
/// tma-refly's options, tma-study): --seed, --particles, --iterations, --threads, --backend,
/// --sequencing.
#include <CLI/CLI.hpp>

#include "adapters/config/solver_config.hpp"

namespace tma::tools {

/// Adds the options to `app`; each one given replaces the profile's setting.
void add_solver_overrides(CLI::App& app, config::SolverOverrides& overrides);

} // namespace tma::tools
