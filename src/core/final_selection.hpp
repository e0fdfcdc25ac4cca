#pragma once
/// @file final_selection.hpp
/// @brief FinalSelection::BestOfIterations (smc_settings.hpp): the best particle of every
/// iteration that competes, ranked per sample, kept as the run goes; at the end the best
/// of the earlier iterations and the last one's are flown in the same fresh winds and the
/// better one is the plan.
#include <cstdint>
#include <vector>

#include "rollout_backend.hpp"
#include "smc_kernels.hpp"
#include "smc_problem.hpp"
#include "smc_settings.hpp"

namespace tma {

/// Per-aircraft log-weights and survival (as a backend's evaluate computes them for one
/// particle) of `plan` over `samples` winds of the RngPurpose::FinalSelection streams.
struct PlanWeights {
  std::vector<double> log_w;
  std::vector<double> survival;
  ParticleRank rank() const { return particle_rank(log_w.data(), survival.data(), static_cast<int>(log_w.size())); }
};

PlanWeights plan_weights(const SmcProblem& problem, const std::vector<Control>& plan, int samples, std::uint64_t seed,
                         std::uint32_t update);

/// particle_rank of a best particle with its sums divided by the samples behind them, so
/// that iterations with different SampleSchedule(J) compare.
ParticleRank per_sample_rank(const BestParticle& b);

/// The best plan of the iterations offered so far.
class IncumbentPlan {
 public:
  /// Keeps `candidate` when it ranks above the incumbent per sample (or there is none);
  /// returns whether it did.
  bool offer(const BestParticle& candidate);
  bool empty() const { return plan_.controls.empty(); }
  const BestParticle& plan() const { return plan_; }

 private:
  BestParticle plan_;
  ParticleRank rank_{};
};

/// The plan of a BestOfIterations run: `last` (the last iteration's best particle) unless
/// the incumbent came from an earlier iteration and ranks above it in
/// settings.final_selection_samples fresh winds; `earlier` says which was taken.
BestParticle choose_final_plan(const IncumbentPlan& incumbent, const BestParticle& last, const SmcProblem& problem,
                               const SmcSettings& settings, std::uint32_t update, bool& earlier);

} // namespace tma
