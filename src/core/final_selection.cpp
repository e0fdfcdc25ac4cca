#include "final_selection.hpp"

#include <cmath>

#include "philox.hpp"
#include "rollout.hpp"

namespace tma {

PlanWeights plan_weights(const SmcProblem& problem, const std::vector<Control>& plan, int samples, std::uint64_t seed,
                         std::uint32_t update) {
  const int n = problem.n_aircraft();
  PlanWeights w;
  w.log_w.assign(static_cast<std::size_t>(n), 0.0);
  w.survival.assign(static_cast<std::size_t>(n), 0.0);
  const ProblemView v = problem.view();
  std::vector<RolloutAircraft> out(static_cast<std::size_t>(n));
  for (int s = 0; s < samples; ++s) {
    RngStream rng(seed, RngPurpose::FinalSelection, update, 0, 0, static_cast<std::uint32_t>(s));
    rollout_sample(v, plan.data(), &rng, out.data());
    for (std::size_t i = 0; i < out.size(); ++i) {
      w.survival[i] += sample_survival(out[i]);
      if (!std::isinf(w.log_w[i])) w.log_w[i] += sample_log_weight(out[i]);
    }
  }
  return w;
}

ParticleRank per_sample_rank(const BestParticle& b) {
  ParticleRank r = particle_rank(b.log_weight.data(), b.survival.data(), static_cast<int>(b.log_weight.size()));
  const double samples = b.samples > 0 ? static_cast<double>(b.samples) : 1.0;
  r.survival_steps /= samples;
  r.log_weight /= samples;
  return r;
}

bool IncumbentPlan::offer(const BestParticle& candidate) {
  const ParticleRank r = per_sample_rank(candidate);
  if (!empty() && !ranks_above(r, rank_)) return false;
  plan_ = candidate;
  rank_ = r;
  return true;
}

BestParticle choose_final_plan(const IncumbentPlan& incumbent, const BestParticle& last, const SmcProblem& problem,
                               const SmcSettings& settings, std::uint32_t update, bool& earlier) {
  earlier = false;
  if (incumbent.empty() || incumbent.plan().iteration == last.iteration) return last;
  const int samples = settings.final_selection_samples;
  const PlanWeights from_last = plan_weights(problem, last.controls, samples, settings.seed, update);
  const PlanWeights from_earlier = plan_weights(problem, incumbent.plan().controls, samples, settings.seed, update);
  if (!ranks_above(from_earlier.rank(), from_last.rank())) return last;
  earlier = true;
  return incumbent.plan();
}

} // namespace tma
