#include "mpc_controller.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "drag.hpp"
#include "flow_field.hpp"
#include "fuel_flow.hpp"
#include "path_stretch.hpp"
#include "rollout.hpp"
#include "smc_problem.hpp"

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

void MpcController::set_sequencing(const SequencingSettings& settings) {
  if (settings.enabled) {
    sequencer_.emplace(settings);
  } else {
    sequencer_.reset();
  }
}

std::vector<std::optional<SequenceSlot>> MpcController::sequence_arrivals(const std::vector<ActiveAircraft>& aircraft,
                                                                          real now_s,
                                                                          std::vector<real>& sequence_distance_m) {
  std::vector<std::optional<SequenceSlot>> out(aircraft.size());
  sequence_distance_m.assign(aircraft.size(), 0.0f);
  if (!sequencer_) return out;
  const SequencingSettings& set = sequencer_->settings();
  const real gate_m = model_.landing.radius_m;
  const real far_tas = model_.approach_speed.entry_tas_mps;
  const real gate_tas = model_.approach_speed.gate_tas_mps;
  FlowFieldSettings nominal = model_.flow;
  nominal.extension_m = 0.0f;
  std::vector<SequenceCandidate> candidates;
  std::map<std::string, std::size_t> index;
  for (std::size_t i = 0; i < aircraft.size(); ++i) {
    const ActiveAircraft& a = aircraft[i];
    if (a.role != Role::Arrival) continue;
    const PerformanceParams& p = perf_table_.at(static_cast<std::size_t>(a.perf_index));
    const RunwayPoint rp = to_runway_frame(arrival_runway_, a.state.x_m, a.state.y_m);
    const real chi_rwy = to_runway_heading(arrival_runway_, a.state.chi_rad);
    // The estimate along the path it flies without traffic: stretched where it is too high
    // for the nominal one (a slot it cannot reach would hold up those behind it).
    FlowFieldSettings own = nominal;
    if (model_.profile.enabled) {
      own.extension_m = join_extension_m(rp, chi_rwy, a.state.z_m, a.state.tas_mps, approach_profile_for(p, model_, a.state),
                                         model_.flow, join_limit_m(arrival_runway_, model_.tma_radius_m, model_.flow.turn_radius_m));
    }
    SequenceCandidate c;
    c.id = a.id;
    c.eta_s = now_s + approach_time_s(flow_sample(rp, own).distance_m, gate_m, far_tas, gate_tas);
    c.wake = wake_category_from_mtow(p.mtow_kg);
    c.approach_tas_mps = gate_tas;
    c.committed = on_final_approach_course(rp, chi_rwy, model_.flow);
    // Low fuel: less left than the reserve's minutes of holding, level and clean at the
    // approach entry speed at 1,500 ft.
    const real holding_kgps =
        fuel_flow_kgps(p, drag_n(p, AeroConfig::Clean, a.state.mass_kg, far_tas, 457.2f, 0.0f, 0.0f));
    const bool low_fuel = a.state.mass_kg - p.oew_kg < set.low_fuel_reserve_min * 60.0f * holding_kgps;
    c.priority = a.emergency ? SequencePriority::Emergency
                             : (low_fuel ? SequencePriority::LowFuel : SequencePriority::None);
    index[a.id] = i;
    candidates.push_back(c);
  }
  for (SequenceSlot s : sequencer_->update(candidates, now_s)) {
    const std::size_t i = index.at(s.id);
    // The path that takes the time it has (the estimate's inverse: no delay, no stretch).
    if (s.target_s > s.eta_s + 1.0f) {
      sequence_distance_m[i] = approach_distance_m(s.target_s - now_s, gate_m, far_tas, gate_tas);
    }
    s.eta_s -= now_s;
    s.target_s -= now_s;
    out[i] = s;
  }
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
  const std::vector<std::optional<SequenceSlot>> sequence =
      sequence_arrivals(aircraft, problem.start_time_s, problem.sequence_distance_m);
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
    p.sequence = sequence[static_cast<std::size_t>(i)];
    if (!p.feasible) ++result.infeasible_aircraft;
    next[p.id] = p.controls;
    result.plans.push_back(std::move(p));
  }
  previous_ = std::move(next);
  return result;
}

} // namespace tma
