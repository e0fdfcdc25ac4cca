#include "smc_optimiser.hpp"

#include "final_selection.hpp"

namespace tma {

SmcResult run_smc(RolloutBackend& backend, const SmcProblem& problem, const SmcSettings& settings,
                  std::uint32_t update, const std::vector<Control>& warm_controls,
                  const std::vector<unsigned char>& warm_mask, std::optional<SteadyTime> deadline) {
  const auto start = std::chrono::steady_clock::now();
  SmcResult r;
  const bool best_of_iterations = settings.final_selection == FinalSelection::BestOfIterations;
  IncumbentPlan incumbent;
  int stalled = 0;
  r.status = backend.load(problem, settings, update, warm_controls, warm_mask);
  for (int j = 1; r.status.ok && j <= settings.iterations; ++j) {
    const int samples = settings.schedule.samples(j);
    r.status = backend.evaluate(j, samples);
    if (!r.status.ok) break;
    r.iterations_done = j;
    r.rollouts += static_cast<long long>(samples) * settings.particles;
    const bool out_of_time = j < settings.iterations && deadline && std::chrono::steady_clock::now() >= *deadline;
    const bool last = j == settings.iterations || out_of_time;
    if (best_of_iterations && samples >= settings.incumbent_min_samples) {
      // Every competing iteration's best is asked for (three small copies from a device).
      BestParticle candidate;
      r.status = backend.best(candidate);
      if (!r.status.ok) break;
      stalled = incumbent.offer(candidate) ? 0 : stalled + 1;
      r.stalled = settings.stop_after_stalled_iterations > 0 && stalled >= settings.stop_after_stalled_iterations;
      if (last || r.stalled) {
        r.stopped_early = out_of_time;  // the budget's end (the advisories' flag), not a stall
        r.best = choose_final_plan(incumbent, candidate, problem, settings, update, r.earlier_plan);
        break;
      }
    } else if (last) {
      // Only the last iteration's best is returned, so it is the only one asked for.
      r.stopped_early = out_of_time;
      r.status = backend.best(r.best);
      if (r.status.ok && best_of_iterations) {
        r.best = choose_final_plan(incumbent, r.best, problem, settings, update, r.earlier_plan);
      }
      break;
    }
    r.status = backend.resample_and_perturb(j);
  }
  r.solve_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  return r;
}

} // namespace tma
