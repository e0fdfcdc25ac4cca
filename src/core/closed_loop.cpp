#include "closed_loop.hpp"

#include <algorithm>
#include <cmath>

#include "angles.hpp"
#include "dynamics.hpp"
#include "flight_envelope.hpp"
#include "landing_envelope.hpp"
#include "separation.hpp"
#include "wind_truth.hpp"

namespace tma {

const char* outcome_name(Outcome o) {
  switch (o) {
    case Outcome::NotEntered: return "not_entered";
    case Outcome::Flying: return "flying";
    case Outcome::Landed: return "landed";
    case Outcome::Exited: return "exited";
    case Outcome::Failed: return "failed";
  }
  return "unknown";
}

namespace {

/// Hold heading, altitude and speed (used only when the solver returned no plan).
Control hold_control() { return Control{0.5f, 0.0f, 0.0f}; }

}  // namespace

SimResult run_closed_loop(const Airport& airport, const Scenario& scenario, MpcController& controller,
                          const std::vector<PerformanceParams>& perf_table, const PlantSettings& plant,
                          const std::function<void(const StepLog&)>& on_step) {
  const ModelSettings& model = controller.model();
  const RunwayFrame arrival_rwy = airport.runway(airport.arrival_runway).frame();
  const std::size_t n = scenario.aircraft.size();
  SimResult res;
  std::vector<AircraftState> state(n);
  res.aircraft.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const ScenarioAircraft& a = scenario.aircraft[i];
    res.aircraft[i].id = a.id;
    res.aircraft[i].type = a.type;
    res.aircraft[i].role = a.role;
    res.aircraft[i].entry_step = a.entry_step;
  }
  double solve_sum = 0;
  // The truth wind: one realisation evolving over the whole run, shared by every aircraft.
  WindTruth wind_truth(plant.wind, model, plant.seed);
  int step = 0;
  for (; step < scenario.max_steps; ++step) {
    for (std::size_t i = 0; i < n; ++i) {
      if (res.aircraft[i].outcome == Outcome::NotEntered && scenario.aircraft[i].entry_step == step) {
        res.aircraft[i].outcome = Outcome::Flying;
        state[i] = scenario.aircraft[i].initial;
      }
    }
    std::vector<std::size_t> flying;
    for (std::size_t i = 0; i < n; ++i) {
      if (res.aircraft[i].outcome == Outcome::Flying) flying.push_back(i);
    }
    const bool more_to_come = std::any_of(res.aircraft.begin(), res.aircraft.end(),
                                          [](const AircraftResult& r) { return r.outcome == Outcome::NotEntered; });
    if (flying.empty() && !more_to_come) break;

    std::vector<ActiveAircraft> active;
    for (std::size_t i : flying) {
      const ScenarioAircraft& a = scenario.aircraft[i];
      active.push_back(ActiveAircraft{a.id, a.role, state[i], a.perf_index, a.desired_bearing_rad,
                                      a.target_alt_m, a.target_tas_mps});
    }
    const UpdateResult upd = controller.update(static_cast<std::uint32_t>(step), active);
    solve_sum += upd.solve_ms;
    res.max_solve_ms = std::max(res.max_solve_ms, upd.solve_ms);

    wind_truth.advance_to(step);

    for (std::size_t f = 0; f < flying.size(); ++f) {
      const std::size_t i = flying[f];
      const ScenarioAircraft& a = scenario.aircraft[i];
      AircraftResult& r = res.aircraft[i];
      const PerformanceParams& perf = perf_table[static_cast<std::size_t>(a.perf_index)];
      const bool have_plan = upd.status.ok && f < upd.plans.size();
      const Control c = have_plan ? upd.plans[f].controls.front() : hold_control();
      const Wind w = wind_truth.at(state[i].x_m, state[i].y_m, state[i].z_m);
      const AeroConfig cfg = aero_config_for(model.approach, a.role, arrival_rwy, state[i]);
      const StepResult sr = step_dynamics(perf, cfg, state[i], c, w, model.dt_s);
      state[i] = sr.next;
      r.fuel_kg += sr.fuel_kg;
      res.trajectory.push_back(TrajectoryRow{step + 1, (step + 1) * model.dt_s, a.id, state[i], c,
                                             have_plan && !upd.plans[f].feasible});
      if (check_state_envelope(model.envelope, state[i], perf.oew_kg) != 0) ++r.envelope_violations;
      const bool finish_now = [&] {
        if (state[i].z_m < 0.0f) { r.outcome = Outcome::Failed; r.failure = "flew into the ground"; return true; }
        if (state[i].mass_kg < perf.oew_kg) { r.outcome = Outcome::Failed; r.failure = "out of fuel"; return true; }
        if (a.role == Role::Arrival && in_landing_envelope(model.landing, arrival_rwy, model.flow.max_radius_m, state[i])) {
          r.outcome = Outcome::Landed;
          return true;
        }
        const real dist = std::sqrt(state[i].x_m * state[i].x_m + state[i].y_m * state[i].y_m);
        if (a.role == Role::Departure && dist >= model.tma_radius_m) {
          r.outcome = Outcome::Exited;
          r.final_bearing_error_deg =
              std::fabs(wrap_pi(std::atan2(state[i].y_m, state[i].x_m) - a.desired_bearing_rad)) * kRadToDeg;
          return true;
        }
        return false;
      }();
      if (finish_now) {
        r.finish_step = step + 1;
        r.time_in_tma_s = (r.finish_step - r.entry_step) * model.dt_s;
      }
    }
    // Separation in the plant among the aircraft that flew this step.
    int losses_now = 0;
    for (std::size_t p = 0; p < flying.size(); ++p) {
      for (std::size_t q = p + 1; q < flying.size(); ++q) {
        const std::size_t i = flying[p], j = flying[q];
        const double dist3 = std::sqrt(std::pow(state[i].x_m - state[j].x_m, 2.0) +
                                       std::pow(state[i].y_m - state[j].y_m, 2.0) +
                                       std::pow(state[i].z_m - state[j].z_m, 2.0));
        for (std::size_t k : {i, j}) res.aircraft[k].min_distance_m = std::min(res.aircraft[k].min_distance_m, dist3);
        if (std::fabs(state[i].z_m - state[j].z_m) < model.separation.vertical_m) {
          const double dh = horizontal_distance_m(state[i], state[j]);
          for (std::size_t k : {i, j}) res.aircraft[k].min_separation_m = std::min(res.aircraft[k].min_separation_m, dh);
        }
        if (!separated(model.separation, state[i], state[j])) {
          ++losses_now;
          ++res.aircraft[i].separation_losses;
          ++res.aircraft[j].separation_losses;
        }
      }
    }
    res.separation_losses += losses_now;
    const StepLog log{step, static_cast<int>(flying.size()), upd.iterations_done, upd.solve_ms,
                      upd.infeasible_aircraft, losses_now};
    res.steps.push_back(log);
    if (on_step) on_step(log);
  }
  res.steps_run = step;
  for (AircraftResult& r : res.aircraft) {
    if (r.outcome == Outcome::Flying) {
      r.outcome = Outcome::Failed;
      r.failure = "still flying at max_steps";
      r.finish_step = step;
      r.time_in_tma_s = (step - r.entry_step) * model.dt_s;
    }
    res.total_fuel_kg += r.fuel_kg;
    res.landed += r.outcome == Outcome::Landed;
    res.exited += r.outcome == Outcome::Exited;
    res.failed += r.outcome == Outcome::Failed || r.outcome == Outcome::NotEntered;
  }
  res.mean_solve_ms = res.steps.empty() ? 0.0 : solve_sum / static_cast<double>(res.steps.size());
  return res;
}

} // namespace tma
