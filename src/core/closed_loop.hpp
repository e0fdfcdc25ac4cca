#pragma once
/// @file closed_loop.hpp
/// @brief Controller and plant in one process (tma-sim): the Plant (plant.hpp) flies the
/// same dynamics as the prediction model with its own wind realisation, applies each first
/// control and records outcomes, fuel and separation.
#include <functional>
#include <vector>

#include "airport.hpp"
#include "mpc_controller.hpp"
#include "plant.hpp"
#include "plant_result.hpp"
#include "scenario.hpp"

namespace tma {

/// Runs the scenario to completion (every aircraft landed, exited or failed) or max_steps.
/// `on_step` (optional) sees each update's log line as it happens.
SimResult run_closed_loop(const Airport& airport, const Scenario& scenario, MpcController& controller,
                          const std::vector<PerformanceParams>& perf_table, const PlantSettings& plant,
                          const std::function<void(const StepLog&)>& on_step = {});

} // namespace tma
