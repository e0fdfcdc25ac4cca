#pragma once
/// @file backend_factory.hpp
/// @brief The rollout backend a solver profile asks for (`backend: auto | cpu | cuda`),
/// through the backend selection of src/gpu: `auto` takes CUDA when this build has it and a
/// device answers, else the CPU, and says so in the log; `cuda` without a device is a
/// start-up error.
#include <memory>

#include "adapters/config/solver_config.hpp"
#include "core/rollout_backend.hpp"

namespace tma::service {

/// Throws std::runtime_error with the selection's reason when the request cannot be met.
std::unique_ptr<RolloutBackend> make_backend(const config::SolverConfig& solver);

} // namespace tma::service
