#include "plan_quality.hpp"

#include "philox.hpp"
#include "rollout.hpp"

namespace tma {

PlanQuality plan_quality(const SmcProblem& problem, const std::vector<Control>& plan, int samples, std::uint64_t seed) {
  PlanQuality q;
  const int n = problem.n_aircraft();
  if (n == 0 || samples < 1 || plan.size() != static_cast<std::size_t>(n * problem.model.horizon)) return q;
  const ProblemView v = problem.view();
  std::vector<RolloutAircraft> out(static_cast<std::size_t>(n));
  long long all_held = 0, aircraft_held = 0;
  double objective = 0;
  for (int s = 0; s < samples; ++s) {
    RngStream rng(seed, RngPurpose::PlanEvaluation, 0, 0, 0, static_cast<std::uint32_t>(s));
    rollout_sample(v, plan.data(), &rng, out.data());
    bool every = true;
    for (const RolloutAircraft& o : out) {
      objective += o.total;
      const bool held = o.violations == 0u;
      aircraft_held += held ? 1 : 0;
      every = every && held;
    }
    all_held += every ? 1 : 0;
  }
  q.mean_objective = objective / (static_cast<double>(samples) * n);
  q.feasible_fraction = static_cast<double>(all_held) / samples;
  q.aircraft_feasible_fraction = static_cast<double>(aircraft_held) / (static_cast<double>(samples) * n);
  return q;
}

} // namespace tma
