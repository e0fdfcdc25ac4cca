/// tma-advisord: the advisory service. Subscribes to aircraft states over DDS, solves every
/// update interval with SMC-MPC within a time budget and publishes advisories and a status.
/// SIGINT/SIGTERM stop it cleanly.
#include <CLI/CLI.hpp>
#include <spdlog/spdlog.h>

#include <csignal>
#include <iostream>

#include "service/advisory_service.hpp"
#include "service/signal_watch.hpp"
#include "update_line.hpp"

int main(int argc, char** argv) {
  using namespace tma::service;
  // First, before any thread exists: every later thread (DDS, solver pool) inherits the
  // blocked SIGINT/SIGTERM, which only the watcher's sigwait() takes.
  StopSignal stop;
  SignalWatch signals([&stop](int sig) {
    spdlog::info("{} received: stopping after the update in progress", sig == SIGINT ? "SIGINT" : "SIGTERM");
    stop.request();
  });

  CLI::App app{"tma-advisord: real-time SMC-MPC advisories for a TMA over DDS"};
  std::string config_path;
  std::optional<int> domain, particles, iterations, threads;
  std::optional<double> rate, budget_fraction, publish_fraction;
  std::optional<std::uint64_t> seed, max_updates;
  std::optional<std::string> backend, solver;
  bool lockstep = false, quiet = false;
  std::string log_level = "info";
  app.add_option("config", config_path, "service YAML (config/service/*.yaml)")->required()->check(CLI::ExistingFile);
  app.add_option("--domain", domain, "DDS domain id (overrides the config)")->check(CLI::Range(0, 232));
  app.add_option("--rate", rate, "clock rate K: K times faster than real time")->check(CLI::Range(0.01, 1000.0));
  app.add_flag("--lockstep", lockstep, "update on the source's frames, no time budget (reproducible)");
  app.add_option("--budget-fraction", budget_fraction, "optimiser budget, fraction of the interval")->check(CLI::Range(0.001, 0.95));
  app.add_option("--publish-fraction", publish_fraction, "publication deadline, fraction of the interval")->check(CLI::Range(0.002, 0.99));
  app.add_option("--solver", solver, "solver profile YAML (overrides the config's)")->check(CLI::ExistingFile);
  app.add_option("--backend", backend, "auto | cpu | cuda (overrides the solver profile)");
  app.add_option("--particles", particles, "particles L (overrides the profile)")->check(CLI::Range(2, 1 << 22));
  app.add_option("--iterations", iterations, "iterations J_max (overrides the profile)")->check(CLI::Range(1, 10000));
  app.add_option("--threads", threads, "CPU worker threads, 0 = all")->check(CLI::Range(0, 1024));
  app.add_option("--seed", seed, "optimiser seed (overrides the profile)");
  app.add_option("--max-updates", max_updates, "stop after this many updates");
  app.add_flag("--quiet", quiet, "no per-update lines");
  app.add_option("--log-level", log_level, "trace | debug | info | warn | error")->capture_default_str();
  CLI11_PARSE(app, argc, argv);
  spdlog::set_level(spdlog::level::from_str(log_level));

  try {
    ServiceConfig config = load_service_config(config_path);
    if (solver) use_solver_profile(config, *solver);
    if (domain) config.dds.domain = *domain;
    if (rate) config.clock.rate = *rate;
    if (lockstep) config.clock.mode = ClockMode::Lockstep;
    if (budget_fraction) config.clock.budget_fraction = *budget_fraction;
    if (publish_fraction) config.clock.publish_fraction = *publish_fraction;
    if (config.clock.publish_fraction <= config.clock.budget_fraction) {
      throw std::runtime_error("the publication deadline must come after the budget (publish-fraction > budget-fraction)");
    }
    if (backend) config.solver.backend = *backend;
    if (particles) config.solver.smc.particles = *particles;
    if (iterations) config.solver.smc.iterations = *iterations;
    if (threads) config.solver.smc.threads = *threads;
    if (seed) config.solver.smc.seed = *seed;
    ServiceOptions options;
    options.max_updates = max_updates;
    AdvisoryService service(std::move(config), options, stop, [quiet](const tma::dds::StatusMessage& s) {
      if (quiet) return;
      std::cout << tma::advisord::update_line(s) << std::endl;
    });
    service.run();
  } catch (const std::exception& e) {
    spdlog::error("{}", e.what());
    return 2;
  }
  return 0;
}
