#include "smc_optimiser.hpp"

namespace tma {

SmcResult run_smc(RolloutBackend& backend, const SmcProblem& problem, const SmcSettings& settings,
                  std::uint32_t update, const std::vector<Control>& warm_controls,
                  const std::vector<unsigned char>& warm_mask, std::optional<SteadyTime> deadline) {
  const auto start = std::chrono::steady_clock::now();
  SmcResult r;
  r.status = backend.load(problem, settings, update, warm_controls, warm_mask);
  for (int j = 1; r.status.ok && j <= settings.iterations; ++j) {
    const int samples = settings.schedule.samples(j);
    r.status = backend.evaluate(j, samples);
    if (!r.status.ok) break;
    r.iterations_done = j;
    r.rollouts += static_cast<long long>(samples) * settings.particles;
    const bool out_of_time = j < settings.iterations && deadline && std::chrono::steady_clock::now() >= *deadline;
    if (j == settings.iterations || out_of_time) {
      // Only the last iteration's best is returned, so it is the only one asked for.
      r.stopped_early = out_of_time;
      r.status = backend.best(r.best);
      break;
    }
    r.status = backend.resample_and_perturb(j);
  }
  r.solve_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  return r;
}

} // namespace tma
