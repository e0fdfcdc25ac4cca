#include "closed_loop.hpp"

#include <algorithm>

namespace tma {

SimResult run_closed_loop(const Airport& airport, const Scenario& scenario, MpcController& controller,
                          const std::vector<PerformanceParams>& perf_table, const PlantSettings& plant_settings,
                          const std::function<void(const StepLog&)>& on_step) {
  Plant plant(airport, scenario, controller.model(), perf_table, plant_settings);
  std::vector<StepLog> steps;
  double solve_sum = 0;
  double max_solve_ms = 0;
  int step = 0;
  for (; step < scenario.max_steps; ++step) {
    if (!plant.begin_step(step)) break;
    const UpdateResult upd = controller.update(static_cast<std::uint32_t>(step), plant.active());
    solve_sum += upd.solve_ms;
    max_solve_ms = std::max(max_solve_ms, upd.solve_ms);

    // Each aircraft flies the first control of its plan; with no plan (the solver failed)
    // it holds.
    const std::size_t n_flying = plant.flying().size();
    std::vector<AppliedControl> controls(n_flying);
    for (std::size_t f = 0; f < n_flying; ++f) {
      const bool have_plan = upd.status.ok && f < upd.plans.size();
      controls[f] = have_plan ? AppliedControl{upd.plans[f].controls.front(), !upd.plans[f].feasible}
                              : AppliedControl{plant_hold_control(), false};
    }
    const int losses_now = plant.advance(controls);
    const StepLog log{step, static_cast<int>(n_flying), upd.iterations_done, upd.solve_ms,
                      upd.infeasible_aircraft, losses_now};
    steps.push_back(log);
    if (on_step) on_step(log);
  }
  SimResult res = plant.finish(step);
  res.steps = std::move(steps);
  res.max_solve_ms = max_solve_ms;
  res.mean_solve_ms = res.steps.empty() ? 0.0 : solve_sum / static_cast<double>(res.steps.size());
  return res;
}

} // namespace tma
