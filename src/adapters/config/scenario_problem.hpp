#pragma once
/// @file scenario_problem.hpp
/// @brief One update's problem from a scenario file's first aircraft, all at their initial
/// states and flying the A320: what tma-bench times and the optimiser tests solve.
#include "adapters/config/scenario_config.hpp"
#include "core/smc_problem.hpp"

namespace tma::config {

/// The first `n` aircraft of `sc` (at most its count) with `model`, the airport's TMA
/// radius and arrival runway and the scenario's wind; prepare_tasks done.
SmcProblem scenario_problem(const ScenarioConfig& sc, const ModelSettings& model, int n);

} // namespace tma::config
