#include "mpc_controller.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "rollout.hpp"

namespace tma {

MpcController::MpcController(ModelSettings model, SmcSettings smc,
                             std::vector<PerformanceParams> perf_table, RunwayFrame arrival_runway,
                             const WindSettings& wind, std::unique_ptr<RolloutBackend> backend)
    : model_(model), smc_(smc), perf_table_(std::move(perf_table)), arrival_runway_(arrival_runway),
      wind_(wind, model_), backend_(std::move(backend)) {}

std::optional<std::vector<Control>> MpcController::shifted_plan(const std::string& id, int steps) const {
  const auto it = previous_.find(id);
  if (it == previous_.end() || it->second.empty()) return std::nullopt;
  const std::vector<Control>& prev = it->second;
  const int h = static_cast<int>(prev.size());
  std::vector<Control> out(static_cast<std::size_t>(h));
  for (int k = 0; k < h; ++k) out[static_cast<std::size_t>(k)] = prev[static_cast<std::size_t>(std::min(k + steps, h - 1))];
  return out;
}

UpdateResult MpcController::update(std::uint32_t update_index,
                                   const std::vector<ActiveAircraft>& aircraft,
                                   std::optional<SteadyTime> deadline) {
  UpdateResult result;
  const int h = model_.horizon;
  const int n = static_cast<int>(aircraft.size());
  if (n == 0) {
    previous_.clear();
    return result;
  }
  SmcProblem problem;
  problem.model = model_;
  problem.perf = perf_table_;
  problem.arrival_runway = arrival_runway_;
  problem.wind = wind_;
  // Updates are one step dt apart (report 3.10), so update k starts at k dt: the clock
  // of the nominal wind's forecasts, the same as the plant's.
  problem.start_time_s = static_cast<real>(update_index) * model_.dt_s;
  std::vector<Control> warm(static_cast<std::size_t>(n * h));
  std::vector<unsigned char> warm_mask(static_cast<std::size_t>(n), 0);
  for (int i = 0; i < n; ++i) {
    const ActiveAircraft& a = aircraft[static_cast<std::size_t>(i)];
    AircraftTask t;
    t.initial = a.state;
    t.role = a.role;
    t.perf_index = a.perf_index;
    t.desired_bearing_rad = a.desired_bearing_rad;
    t.target_alt_m = a.target_alt_m;
    t.target_tas_mps = a.target_tas_mps;
    if (auto flown = shifted_plan(a.id, 0); flown && !flown->empty()) {
      t.previous_control = flown->front();  // the control the last update gave it
      t.has_previous = 1;
    }
    problem.tasks.push_back(t);
    if (auto prev = shifted_plan(a.id, 1); prev && static_cast<int>(prev->size()) == h) {
      std::copy(prev->begin(), prev->end(), warm.begin() + i * h);
      warm_mask[static_cast<std::size_t>(i)] = 1;
    }
  }
  prepare_tasks(problem);
  const SmcResult smc = run_smc(*backend_, problem, smc_, update_index, warm, warm_mask, deadline);
  result.status = smc.status;
  result.iterations_done = smc.iterations_done;
  result.stopped_early = smc.stopped_early;
  result.rollouts = smc.rollouts;
  result.solve_ms = smc.solve_ms;
  if (!smc.status.ok) return result;

  // Nominal prediction and per-term costs of the chosen plan.
  std::vector<AircraftState> traj(static_cast<std::size_t>(n * h));
  std::vector<CostBreakdown> costs(static_cast<std::size_t>(n));
  std::vector<RolloutAircraft> out(static_cast<std::size_t>(n));
  const ProblemView view = problem.view();
  rollout_sample(view, smc.best.controls.data(), nullptr, out.data(), RolloutRecord{traj.data(), costs.data()});

  std::map<std::string, std::vector<Control>> next;
  for (int i = 0; i < n; ++i) {
    AircraftPlan p;
    p.id = aircraft[static_cast<std::size_t>(i)].id;
    p.controls.assign(smc.best.controls.begin() + i * h, smc.best.controls.begin() + (i + 1) * h);
    p.predicted.assign(traj.begin() + i * h, traj.begin() + (i + 1) * h);
    p.costs = costs[static_cast<std::size_t>(i)];
    p.feasible = std::isfinite(smc.best.log_weight[static_cast<std::size_t>(i)]);
    p.predicted_landing = out[static_cast<std::size_t>(i)].landed_step != 0;
    if (!p.feasible) ++result.infeasible_aircraft;
    next[p.id] = p.controls;
    result.plans.push_back(std::move(p));
  }
  previous_ = std::move(next);
  return result;
}

} // namespace tma
