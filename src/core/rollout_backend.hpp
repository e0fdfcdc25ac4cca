#pragma once
/// @file rollout_backend.hpp
/// @brief The only seam between CPU and GPU (ARCHITECTURE decision 2): a backend owns the
/// particles of one update and evaluates, resamples, perturbs and ranks them.
#include <cstdint>
#include <string>
#include <vector>

#include "aircraft_state.hpp"
#include "smc_problem.hpp"
#include "smc_settings.hpp"

namespace tma {

/// Outcome of a backend call: ok, or a reason the caller can act on (fall back, flag).
struct BackendStatus {
  bool ok = true;
  std::string reason;
  static BackendStatus success() { return {}; }
  static BackendStatus failure(std::string why) { return {false, std::move(why)}; }
};

/// The best particle of an evaluated iteration: the largest product of per-aircraft
/// weights (report "Final Sample Selection"), computed in log space.
struct BestParticle {
  int particle = -1;
  int iteration = 0;
  int samples = 0;                   ///< samples each weight accumulated
  std::vector<Control> controls;     ///< [n_aircraft * H]
  std::vector<double> log_weight;    ///< [n_aircraft], -inf where a constraint failed
  std::vector<double> survival;      ///< [n_aircraft], smc_kernels.hpp survival_of over the samples
  int failed_aircraft = 0;           ///< aircraft with zero weight in this particle
};

class RolloutBackend {
 public:
  virtual ~RolloutBackend() = default;
  virtual std::string name() const = 0;

  /// Takes the problem of one update and sets every particle's controls: uniform within
  /// the bounds, except warm-start particles (`warm_controls`, [n_aircraft * H], empty for
  /// none; `warm_mask[i]` says which aircraft have a previous plan).
  virtual BackendStatus load(const SmcProblem& problem, const SmcSettings& settings,
                             std::uint32_t update, const std::vector<Control>& warm_controls,
                             const std::vector<unsigned char>& warm_mask) = 0;

  /// Algorithm 1 inner loop for iteration J: every particle draws `samples` disturbance
  /// realisations; per-aircraft log-weights restart at log(1/L) (dropped: a constant) and
  /// accumulate log J_T, or become -inf on a constraint failure. Returns once the weights
  /// are computed, so that the caller's clock says when the iteration ended.
  virtual BackendStatus evaluate(int iteration, int samples) = 0;

  /// Best particle of the last evaluated iteration (run_smc asks once, for the iteration it
  /// stops after: a device backend copies the plan back only then).
  virtual BackendStatus best(BestParticle& out) = 0;

  /// Per-aircraft systematic resampling by the last weights, then perturbation.
  virtual BackendStatus resample_and_perturb(int iteration) = 0;
};

} // namespace tma
