/// tma-bench: time one MPC update (the whole SMC run of Algorithm 1) on the committed bench
/// scenario for several aircraft counts N and particle counts L, on the CPU and the GPU in
/// the same run; print a table, write JSON; sweep the rollout kernel's block size.
#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <stdexcept>
#include <iostream>
#include <string>
#include <thread>
#include <vector>

#include "adapters/config/default_file.hpp"
#include "adapters/config/scenario_config.hpp"
#include "adapters/config/scenario_problem.hpp"
#include "adapters/config/solver_config.hpp"
#include "core/cpu_backend.hpp"
#include "core/performance.hpp"
#include "core/plan_quality.hpp"
#include "core/separation_partners.hpp"
#include "core/smc_optimiser.hpp"
#include "gpu/backend_factory.hpp"
#if defined(TMA_HAVE_CUDA)
#include "gpu/cuda_backend.hpp"
#endif

namespace {

using namespace tma;

struct Row {
  std::string backend;
  int aircraft = 0, particles = 0, iterations_asked = 0;
  int block_asked = 0;     ///< GPU rows: threads per block asked of the rollout kernel
  int block_launched = 0;  ///< GPU rows: threads per block it launched with (whole particles)
  double median_ms = 0;
  int iterations_done = 0;
  long long rollouts = 0;
  double rollouts_per_s = 0, aircraft_steps_per_s = 0;
  double ratio = 0;  ///< GPU aircraft-steps/s over CPU's, same N and L
  std::string failure;  ///< why the backend stopped (empty: every update ran)
  bool culled = true;       ///< separation pairs culled (separation_culling.hpp)
  int pairs_checked = 0;    ///< pairs the rollouts check, of n (n - 1) / 2
  /// The chosen plans' quality (plan_quality.hpp) over the timed updates, each with its
  /// own random numbers (the update index): mean and standard deviation of the objective,
  /// and the mean fraction of evaluation winds in which every aircraft met every constraint.
  double objective_mean = 0, objective_sd = 0, feasible_mean = 0;
  bool best_of_iterations = false;  ///< FinalSelection::BestOfIterations
  int earlier_picks = 0;            ///< timed updates whose plan came from an earlier iteration
  double iterations_mean = 0;       ///< iterations run, mean over the timed updates (a stall stops early)
};

/// Threads per block the backend's rollout kernel launched with (0: not a GPU backend).
int launched_block_threads(const RolloutBackend& backend) {
#if defined(TMA_HAVE_CUDA)
  if (const auto* g = dynamic_cast<const gpu::CudaBackend*>(&backend)) return g->rollout_block_threads();
#endif
  (void)backend;
  return 0;
}

int pairs_checked(const SmcProblem& p) {
  const ProblemView v = p.view();
  int kept = 0;
  for (int i = 0; i < v.n_aircraft; ++i) {
    for (int j = i + 1; j < v.n_aircraft; ++j) kept += checks_pair(v, i, j) ? 1 : 0;
  }
  return kept;
}

/// Evaluation winds per chosen plan, drawn apart from the optimiser's (plan_quality.hpp).
constexpr std::uint64_t kQualitySeed = 20261224;

Row measure(RolloutBackend& backend, const std::string& name, const SmcProblem& p, SmcSettings s, int repeats,
            int block_asked, int quality_samples) {
  std::vector<double> ms, objectives, feasible;
  int row_earlier = 0, row_runs = 0;
  double row_iterations = 0;
  SmcResult last = run_smc(backend, p, s, 1000, {}, {});  // warm-up: allocation, module load
  for (int r = 0; r < repeats && last.status.ok; ++r) {
    const auto t0 = std::chrono::steady_clock::now();
    last = run_smc(backend, p, s, static_cast<std::uint32_t>(r), {}, {});
    ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
    if (!last.status.ok) {
      std::cerr << name << ": " << last.status.reason << "\n";
      break;
    }
    row_earlier += last.earlier_plan ? 1 : 0;
    row_iterations += last.iterations_done;
    ++row_runs;
    if (quality_samples > 0) {
      const PlanQuality q = plan_quality(p, last.best.controls, quality_samples, kQualitySeed);
      objectives.push_back(q.mean_objective);
      feasible.push_back(q.feasible_fraction);
    }
  }
  std::sort(ms.begin(), ms.end());
  if (ms.empty()) ms.push_back(0.0);  // the warm-up failed
  Row row;
  if (!last.status.ok) row.failure = last.status.reason;
  row.backend = name;
  row.aircraft = p.n_aircraft();
  row.particles = s.particles;
  row.iterations_asked = s.iterations;
  row.block_asked = block_asked;
  row.block_launched = launched_block_threads(backend);
  row.median_ms = ms[ms.size() / 2];
  row.iterations_done = last.iterations_done;
  row.rollouts = last.rollouts;
  row.rollouts_per_s = static_cast<double>(last.rollouts) / (row.median_ms * 1e-3);
  row.aircraft_steps_per_s = row.rollouts_per_s * p.n_aircraft() * p.model.horizon;
  row.culled = p.model.separation.cull_distant_pairs;
  row.best_of_iterations = s.final_selection == FinalSelection::BestOfIterations;
  row.earlier_picks = row_earlier;
  row.iterations_mean = row_runs > 0 ? row_iterations / row_runs : 0.0;
  row.pairs_checked = pairs_checked(p);
  if (!objectives.empty()) {
    const double count = static_cast<double>(objectives.size());
    double sum = 0, sum_sq = 0, held = 0;
    for (std::size_t k = 0; k < objectives.size(); ++k) {
      sum += objectives[k];
      sum_sq += objectives[k] * objectives[k];
      held += feasible[k];
    }
    row.objective_mean = sum / count;
    row.objective_sd = count > 1 ? std::sqrt(std::max(0.0, (sum_sq - sum * sum / count) / (count - 1))) : 0.0;
    row.feasible_mean = held / count;
  }
  return row;
}

void print(const std::vector<Row>& rows, std::ostream& out) {
  char line[256];
  std::snprintf(line, sizeof line, "%-6s %4s %8s %5s %6s %8s %12s %6s %12s %12s %14s %9s %11s %9s %8s %8s %9s %7s\n", "backend",
                "N", "L", "J", "block", "launched", "ms/update", "iters", "rollouts", "rollouts/s", "acft-steps/s",
                "GPU/CPU", "pairs", "objective", "sd", "feasible", "selection", "J run");
  out << line;
  for (const Row& r : rows) {
    const std::string pairs = std::to_string(r.pairs_checked) + "/" + std::to_string(r.aircraft * (r.aircraft - 1) / 2) +
                              (r.culled ? "" : "*");
    std::snprintf(line, sizeof line, "%-6s %4d %8d %5d %6s %8s %12.1f %6d %12.4g %12.4g %14.4g %9s %11s %9.4f %8.4f %8.3f %9s %7.1f\n",
                  r.backend.c_str(), r.aircraft, r.particles, r.iterations_asked,
                  r.block_asked > 0 ? std::to_string(r.block_asked).c_str() : "-",
                  r.block_launched > 0 ? std::to_string(r.block_launched).c_str() : "-", r.median_ms, r.iterations_done,
                  static_cast<double>(r.rollouts), r.rollouts_per_s, r.aircraft_steps_per_s,
                  r.ratio > 0 ? (std::to_string(static_cast<long long>(r.ratio + 0.5)) + "x").c_str() : "-",
                  pairs.c_str(), r.objective_mean, r.objective_sd, r.feasible_mean,
                  r.best_of_iterations ? ("B " + std::to_string(r.earlier_picks)).c_str() : "L", r.iterations_mean);
    out << line;
    if (!r.failure.empty()) out << "       FAILED: " << r.failure << "\n";
  }
}

nlohmann::json row_json(const Row& r) {
  return {{"backend", r.backend},
          {"aircraft", r.aircraft},
          {"particles", r.particles},
          {"iterations_asked", r.iterations_asked},
          {"block_asked", r.block_asked},
          {"block_launched", r.block_launched},
          {"median_ms", r.median_ms},
          {"iterations_done", r.iterations_done},
          {"rollouts", r.rollouts},
          {"rollouts_per_s", r.rollouts_per_s},
          {"aircraft_steps_per_s", r.aircraft_steps_per_s},
          {"gpu_over_cpu", r.ratio},
          {"culled", r.culled},
          {"pairs_checked", r.pairs_checked},
          {"objective_mean", r.objective_mean},
          {"objective_sd", r.objective_sd},
          {"feasible_mean", r.feasible_mean},
          {"final_selection", r.best_of_iterations ? "best_of_iterations" : "last_iteration"},
          {"earlier_picks", r.earlier_picks},
          {"iterations_mean", r.iterations_mean},
          {"failure", r.failure}};
}

void write_json(const std::string& path, const std::string& device, const std::vector<Row>& rows,
                const std::vector<Row>& sweep) {
  auto list = [](const std::vector<Row>& rs) {
    nlohmann::json a = nlohmann::json::array();
    for (const Row& r : rs) a.push_back(row_json(r));
    return a;
  };
  const nlohmann::json j = {{"device", device}, {"rows", list(rows)}, {"block_sweep", list(sweep)}};
  std::ofstream(path) << j.dump(2) << "\n";
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"tma-bench: time SMC-MPC updates on the CPU and the GPU"};
  // Empty: found at run time (default_file.hpp), so a copied binary (the GPU machine builds
  // in its own tree) needs no source path baked in.
  std::string scenario, solver;
  std::string json = "bench.json";
  std::vector<int> aircraft{1, 5, 10, 20, 40};
  std::vector<int> particles{1024, 10240, 102400};
  std::vector<int> blocks{32, 64, 128, 256, 512, 1024};
  int repeats = 3, cpu_iterations = 0, cpu_max_particles = 10240, cpu_max_aircraft = 10, cpu_threads = 0, device = 0;
  bool no_gpu = false, no_cpu = false, xorwow = false;
  std::vector<int> iterations;  // J_max values (empty: the profile's)
  std::string cull = "profile";
  int quality_samples = 256;
  std::string selection = "profile";
  int stall = -1, min_samples = -1;
  app.add_option("--scenario", scenario,
                 "bench scenario (first N aircraft; default: config/scenarios/bench.yaml in the working folder or a "
                 "folder above the executable)");
  app.add_option("--solver", solver,
                 "solver profile (J_max, schedule, model; default: config/solver/report.yaml, found likewise)");
  app.add_option("--aircraft", aircraft, "aircraft counts N");
  app.add_option("--particles", particles, "particle counts L");
  app.add_option("--blocks", blocks,
                 "threads per block asked of the rollout kernel in the sweep (N = 10, L = 10,240; a block holds "
                 "whole particles, at least one)");
  app.add_option("--repeats", repeats, "timed updates per row (median)");
  app.add_option("--cpu-iterations", cpu_iterations, "J_max of the CPU rows (0 = the profile's); fewer keeps it short");
  app.add_option("--cpu-max-particles", cpu_max_particles);
  app.add_option("--cpu-max-aircraft", cpu_max_aircraft);
  app.add_option("--cpu-threads", cpu_threads, "0 = all");
  app.add_option("--device", device, "CUDA device");
  app.add_option("--json", json, "JSON output");
  app.add_flag("--no-gpu", no_gpu);
  app.add_flag("--no-cpu", no_cpu);
  app.add_flag("--xorwow", xorwow, "GPU rows draw the disturbances with cuRAND XORWOW instead of Philox");
  app.add_option("--iterations", iterations, "J_max values to time, each a row (default: the profile's)");
  app.add_option("--cull", cull,
                 "separation pairs culled (core/separation_culling.hpp): profile (its separation.cull_distant_pairs), "
                 "on, off, or both (every row twice; '*' marks the rows that check every pair)")
      ->check(CLI::IsMember({"profile", "on", "off", "both"}));
  app.add_option("--quality-samples", quality_samples,
                 "winds each chosen plan is scored in afterwards (core/plan_quality.hpp; 0: none)")
      ->check(CLI::Range(0, 100000));
  app.add_option("--final-selection", selection,
                 "profile (its smc.final_selection), last_iteration (the report's) or best_of_iterations (the "
                 "'selection' column: L, or B and the updates whose plan came from an earlier iteration)")
      ->check(CLI::IsMember({"profile", "last_iteration", "best_of_iterations"}));
  app.add_option("--stall", stall, "smc.stop_after_stalled_iterations for best_of_iterations (-1: the profile's)");
  app.add_option("--min-samples", min_samples, "smc.incumbent_min_samples (-1: the profile's)");
  CLI11_PARSE(app, argc, argv);
  try {
    if (scenario.empty()) scenario = config::find_default_file("config/scenarios/bench.yaml", "--scenario");
    if (solver.empty()) solver = config::find_default_file("config/solver/report.yaml", "--solver");
  } catch (const std::runtime_error& e) {
    std::cerr << "tma-bench: " << e.what() << "\n";
    return 2;
  }

  const config::SolverConfig sv = config::load_solver_config(solver);
  const PerformanceParams a320 = a320_performance();
  const config::ScenarioConfig sc = config::load_scenario_config(
      scenario, sv.model, [](const std::string&) { return 0; }, [&](int) -> const PerformanceParams& { return a320; });

  std::string device_name = "none";
  std::unique_ptr<RolloutBackend> gpu;
#if defined(TMA_HAVE_CUDA)
  std::string why;
  const gpu::DisturbanceGenerator generator =
      xorwow ? gpu::DisturbanceGenerator::Xorwow : gpu::DisturbanceGenerator::Philox;
  if (!no_gpu && gpu::cuda_device_available(device, why)) {
    gpu = std::make_unique<gpu::CudaBackend>(gpu::CudaBackendSettings{device, 128, generator});
    device_name = gpu::cuda_device_description(device) + (xorwow ? ", cuRAND XORWOW disturbances" : "");
  } else if (!no_gpu) {
    std::cout << "no GPU: " << why << "\n";
  }
#endif
  std::cout << "device: " << device_name << "; CPU threads: " << (cpu_threads > 0 ? cpu_threads : static_cast<int>(std::thread::hardware_concurrency()))
            << "; J_max " << sv.smc.iterations << ", SampleSchedule floor(" << sv.smc.schedule.base << " + "
            << sv.smc.schedule.scale << " e^(" << sv.smc.schedule.rate << " J)), H " << sv.model.horizon
            << "; GPU disturbances " << (xorwow ? "cuRAND XORWOW" : "Philox") << "\n";
  CpuBackend cpu(cpu_threads);
  std::vector<Row> rows;
  if (iterations.empty()) iterations.push_back(sv.smc.iterations);
  std::vector<bool> cull_settings;
  if (cull == "profile") cull_settings = {sv.model.separation.cull_distant_pairs};
  if (cull == "on" || cull == "both") cull_settings.push_back(true);
  if (cull == "off" || cull == "both") cull_settings.push_back(false);
  for (int n : aircraft) {
    if (n > static_cast<int>(sc.scenario.aircraft.size())) continue;
    for (bool culled : cull_settings) {
      ModelSettings model = sv.model;
      model.separation.cull_distant_pairs = culled;
      const SmcProblem p = config::scenario_problem(sc, model, n);
      for (int l : particles) {
        for (int j_max : iterations) {
          SmcSettings s = sv.smc;
          s.particles = l;
          s.iterations = j_max;
          s.warm_start = false;
          if (selection != "profile") {
            s.final_selection =
                selection == "best_of_iterations" ? FinalSelection::BestOfIterations : FinalSelection::LastIteration;
          }
          if (stall >= 0) s.stop_after_stalled_iterations = stall;
          if (min_samples >= 0) s.incumbent_min_samples = min_samples;
          double cpu_rate = 0;
          if (!no_cpu && l <= cpu_max_particles && n <= cpu_max_aircraft) {
            SmcSettings sc_cpu = s;
            if (cpu_iterations > 0) sc_cpu.iterations = cpu_iterations;
            rows.push_back(measure(cpu, "cpu", p, sc_cpu, repeats, 0, quality_samples));
            cpu_rate = rows.back().aircraft_steps_per_s;
            print({rows.back()}, std::cerr);
          }
          if (gpu) {
            rows.push_back(measure(*gpu, "cuda", p, s, repeats, 128, quality_samples));
            if (cpu_rate > 0) rows.back().ratio = rows.back().aircraft_steps_per_s / cpu_rate;
            print({rows.back()}, std::cerr);
          }
        }
      }
    }
  }
  std::vector<Row> sweep;
#if defined(TMA_HAVE_CUDA)
  if (gpu && static_cast<int>(sc.scenario.aircraft.size()) >= 10) {
    const SmcProblem p = config::scenario_problem(sc, sv.model, 10);
    for (int b : blocks) {
      gpu::CudaBackend g(gpu::CudaBackendSettings{device, b, generator});
      SmcSettings s = sv.smc;
      s.particles = 10240;
      s.warm_start = false;
      sweep.push_back(measure(g, "cuda", p, s, repeats, b, 0));
    }
  }
#endif
  std::cout << "\nMPC update (whole SMC run), median of " << repeats << ":\n";
  print(rows, std::cout);
  if (!sweep.empty()) {
    std::cout << "\nblock-size sweep, N = 10, L = 10,240:\n";
    print(sweep, std::cout);
  }
  write_json(json, device_name, rows, sweep);
  std::cout << "wrote " << json << "\n";
  // A row whose backend failed is in the table and the JSON with its reason; the exit code
  // says so too, for scripts.
  for (const std::vector<Row>* set : {&rows, &sweep}) {
    for (const Row& r : *set) {
      if (!r.failure.empty()) return 1;
    }
  }
  return 0;
}
