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
    r.status = backend.best(r.best);
    if (!r.status.ok) break;
    r.iterations_done = j;
    r.rollouts += static_cast<long long>(samples) * settings.particles;
    if (j == settings.iterations) break;
    if (deadline && std::chrono::steady_clock::now() >= *deadline) {
      r.stopped_early = true;
      break;
    }
    r.status = backend.resample_and_perturb(j);
  }
  r.solve_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  return r;
}

} // namespace tma
