#pragma once
/// @file solver_config.hpp
/// @brief Solver profile files (`config/solver/*.yaml`): SMC settings, MPC window and the
/// model's constraints and cost weights.
#include <cstdint>
#include <optional>
#include <string>

#include "config_node.hpp"
#include "core/backend_request.hpp"
#include "core/landing_sequence.hpp"
#include "core/model_settings.hpp"
#include "core/smc_settings.hpp"

namespace tma::config {

struct SolverConfig {
  std::string name = "default";
  std::string backend = "cpu";  ///< auto | cpu | cuda
  int cuda_device = 0;
  int cuda_block_size = 128;   ///< threads per block asked of the rollout kernel (whole particles, at least one)
  std::string cuda_disturbances = "philox";  ///< philox (the CPU's numbers) | xorwow (cuRAND, the report's)
  SmcSettings smc;
  ModelSettings model;
  SequencingSettings sequencing;  ///< the landing sequence (core/landing_sequence.hpp)
};

/// Reads a solver profile; every key optional (defaults: SPEC), unknown keys rejected.
SolverConfig load_solver_config(const std::string& path);
SolverConfig read_solver_config(ConfigNode& node);

/// A run's replacements for a profile's settings (tma-sim's, tma-refly's and tma-study's
/// command lines: tools/dataset-cli add_solver_overrides); each one given wins.
struct SolverOverrides {
  std::optional<std::uint64_t> seed;
  std::optional<int> particles, iterations, threads;
  std::optional<std::string> backend;  ///< auto | cpu | cuda
  std::optional<bool> sequencing;      ///< the landing sequence on or off
};

/// `solver` with the given overrides applied; throws std::invalid_argument when the landing
/// sequence is asked of a profile without path stretching (it would do nothing).
void apply_solver_overrides(const SolverOverrides& overrides, SolverConfig& solver);

/// The backend a profile asks for (its backend, cuda_* keys and smc.threads), as the
/// service and tma-sim hand it to make_backend.
BackendRequest backend_request(const SolverConfig& solver);

} // namespace tma::config
