#include "solver_cli.hpp"

namespace tma::tools {

void add_solver_overrides(CLI::App& app, config::SolverOverrides& o) {
  app.add_option("--seed", o.seed, "optimiser seed (overrides the profile)");
  app.add_option("--particles", o.particles, "particles L (overrides the profile)")->check(CLI::Range(2, 1 << 22));
  app.add_option("--iterations", o.iterations, "iterations J_max (overrides the profile)")->check(CLI::Range(1, 10000));
  app.add_option("--threads", o.threads, "CPU worker threads, 0 = all (overrides the profile)")
      ->check(CLI::Range(0, 1024));
  app.add_option("--backend", o.backend, "auto | cpu | cuda (overrides the profile)")
      ->check(CLI::IsMember({"auto", "cpu", "cuda"}));
  app.add_option("--sequencing", o.sequencing,
                 "on | off: the landing sequence, arrivals spaced at the threshold by wake category, low fuel "
                 "and emergencies first (overrides the profile's sequencing.enabled)");
}

} // namespace tma::tools
