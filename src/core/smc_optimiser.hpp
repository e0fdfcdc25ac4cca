#pragma once
/// @file smc_optimiser.hpp
/// @brief Algorithm 1 driven through a RolloutBackend, anytime (ARCHITECTURE decision 5):
/// when the time budget runs out it stops after the iteration in progress and returns the
/// best particle of the last completed iteration.
#include <chrono>
#include <optional>
#include <vector>

#include "rollout_backend.hpp"

namespace tma {

struct SmcResult {
  BackendStatus status;
  BestParticle best;          ///< the chosen plan (largest product of weights)
  /// FinalSelection::BestOfIterations: the plan came from an earlier iteration than the
  /// last one run, and the run stopped because the best plan had stalled.
  bool earlier_plan = false;
  bool stalled = false;
  int iterations_done = 0;
  bool stopped_early = false; ///< the budget ended the run before J_max
  long long rollouts = 0;     ///< particle-samples simulated (each covers all aircraft)
  double solve_ms = 0;
};

using SteadyTime = std::chrono::steady_clock::time_point;

/// Runs one update. `deadline` empty means no budget.
SmcResult run_smc(RolloutBackend& backend, const SmcProblem& problem, const SmcSettings& settings,
                  std::uint32_t update, const std::vector<Control>& warm_controls,
                  const std::vector<unsigned char>& warm_mask,
                  std::optional<SteadyTime> deadline = std::nullopt);

} // namespace tma
