#include "plant.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "angles.hpp"
#include "dynamics.hpp"
#include "flight_envelope.hpp"
#include "landing_envelope.hpp"
#include "separation.hpp"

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

Plant::Plant(const Airport& airport, Scenario scenario, const ModelSettings& model,
             std::vector<PerformanceParams> perf_table, const PlantSettings& settings)
    : scenario_(std::move(scenario)), model_(model), perf_(std::move(perf_table)),
      arrival_rwy_(airport.runway(airport.arrival_runway).frame()),
      wind_truth_(settings.wind, model, settings.seed) {
  const std::size_t n = scenario_.aircraft.size();
  state_.resize(n);
  res_.aircraft.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const ScenarioAircraft& a = scenario_.aircraft[i];
    if (a.perf_index < 0 || static_cast<std::size_t>(a.perf_index) >= perf_.size()) {
      throw std::out_of_range("Plant: aircraft " + a.id + " has performance index " + std::to_string(a.perf_index) +
                              ", the table has " + std::to_string(perf_.size()) + " rows");
    }
    res_.aircraft[i].id = a.id;
    res_.aircraft[i].type = a.type;
    res_.aircraft[i].role = a.role;
    res_.aircraft[i].entry_step = a.entry_step;
  }
}

bool Plant::begin_step(int step) {
  if (step != step_ + 1) {
    throw std::logic_error("Plant: step " + std::to_string(step) + " after step " + std::to_string(step_));
  }
  step_ = step;
  const std::size_t n = scenario_.aircraft.size();
  for (std::size_t i = 0; i < n; ++i) {
    AircraftResult& r = res_.aircraft[i];
    if (r.outcome != Outcome::NotEntered || scenario_.aircraft[i].entry_step > step) continue;
    if (scenario_.aircraft[i].role == Role::Departure && !clear_for_departure(i)) {
      ++r.release_delay_steps;  // held on the ground until its start is clear
      continue;
    }
    r.outcome = Outcome::Flying;
    r.entry_step = step;
    state_[i] = scenario_.aircraft[i].initial;
    r.fuel_remaining_kg = state_[i].mass_kg - perf_[static_cast<std::size_t>(scenario_.aircraft[i].perf_index)].oew_kg;
  }
  flying_.clear();
  for (std::size_t i = 0; i < n; ++i) {
    if (res_.aircraft[i].outcome == Outcome::Flying) flying_.push_back(i);
  }
  const bool more_to_come = std::any_of(res_.aircraft.begin(), res_.aircraft.end(),
                                        [](const AircraftResult& r) { return r.outcome == Outcome::NotEntered; });
  return !flying_.empty() || more_to_come;
}

bool Plant::clear_for_departure(std::size_t i) const {
  // A tower releases a departure only when its start is separated from the traffic in the
  // air, with the optimiser's planning buffer: a start inside the minima is a loss no plan
  // can avoid (seen with an arrival going around over the runway at the release time).
  const SeparationMinima release = planning_minima(model_.separation);
  const AircraftState& start = scenario_.aircraft[i].initial;
  for (std::size_t j = 0; j < state_.size(); ++j) {
    if (res_.aircraft[j].outcome == Outcome::Flying && !separated(release, start, state_[j])) return false;
  }
  return true;
}

std::vector<ActiveAircraft> Plant::active() const {
  std::vector<ActiveAircraft> active;
  active.reserve(flying_.size());
  for (std::size_t i : flying_) {
    const ScenarioAircraft& a = scenario_.aircraft[i];
    active.push_back(ActiveAircraft{a.id, a.role, state_[i], a.perf_index, a.desired_bearing_rad,
                                    a.target_alt_m, a.target_tas_mps, a.emergency});
  }
  return active;
}

int Plant::advance(const std::vector<AppliedControl>& controls) {
  if (controls.size() != flying_.size()) {
    throw std::invalid_argument("Plant: " + std::to_string(controls.size()) + " controls for " +
                                std::to_string(flying_.size()) + " flying aircraft");
  }
  wind_truth_.advance_to(step_);
  for (std::size_t f = 0; f < flying_.size(); ++f) {
    const std::size_t i = flying_[f];
    const ScenarioAircraft& a = scenario_.aircraft[i];
    AircraftResult& r = res_.aircraft[i];
    const PerformanceParams& perf = perf_[static_cast<std::size_t>(a.perf_index)];
    const Control c = controls[f].control;
    const Wind w = wind_truth_.at(state_[i].x_m, state_[i].y_m, state_[i].z_m);
    const AeroConfig cfg = aero_config_for(model_.approach, a.role, arrival_rwy_, state_[i]);
    const StepResult sr = step_dynamics(perf, cfg, state_[i], c, w, model_.dt_s);
    state_[i] = sr.next;
    r.fuel_kg += sr.fuel_kg;
    r.fuel_remaining_kg = state_[i].mass_kg - perf.oew_kg;
    res_.trajectory.push_back(
        TrajectoryRow{step_ + 1, (step_ + 1) * model_.dt_s, a.id, state_[i], c, controls[f].infeasible_plan});
    if (check_state_envelope(model_.envelope, state_[i], perf.oew_kg) != 0) ++r.envelope_violations;
    finish_if_done(i);
  }
  const int losses = record_separation();
  res_.separation_losses += losses;
  return losses;
}

void Plant::finish_if_done(std::size_t i) {
  const ScenarioAircraft& a = scenario_.aircraft[i];
  const PerformanceParams& perf = perf_[static_cast<std::size_t>(a.perf_index)];
  const AircraftState& s = state_[i];
  AircraftResult& r = res_.aircraft[i];
  const bool finish_now = [&] {
    if (s.z_m < 0.0f) { r.outcome = Outcome::Failed; r.failure = "flew into the ground"; return true; }
    if (s.mass_kg < perf.oew_kg) { r.outcome = Outcome::Failed; r.failure = "out of fuel"; return true; }
    // Below half the envelope's minimum speed the point-mass model no longer describes
    // flight (a stall: drag grows without bound and the speed goes negative); seen with a
    // recorded departure entering above the envelope's maximum speed, no plan feasible.
    if (!(s.tas_mps >= 0.5f * model_.envelope.tas_min_mps)) {
      r.outcome = Outcome::Failed;
      r.failure = "stalled (TAS below half the envelope's minimum)";
      return true;
    }
    if (a.role == Role::Arrival && in_landing_envelope(model_.landing, arrival_rwy_, model_.flow, s)) {
      r.outcome = Outcome::Landed;
      return true;
    }
    const real dist = std::sqrt(s.x_m * s.x_m + s.y_m * s.y_m);
    if (a.role == Role::Departure && dist >= model_.tma_radius_m) {
      r.outcome = Outcome::Exited;
      r.final_bearing_error_deg = std::fabs(wrap_pi(std::atan2(s.y_m, s.x_m) - a.desired_bearing_rad)) * kRadToDeg;
      return true;
    }
    return false;
  }();
  if (finish_now) {
    r.finish_step = step_ + 1;
    r.time_in_tma_s = (r.finish_step - r.entry_step) * model_.dt_s;
  }
}

int Plant::record_separation() {
  // Among the aircraft that flew this step, including those that finished in it.
  int losses = 0;
  for (std::size_t p = 0; p < flying_.size(); ++p) {
    for (std::size_t q = p + 1; q < flying_.size(); ++q) {
      const std::size_t i = flying_[p], j = flying_[q];
      const AircraftState& si = state_[i];
      const AircraftState& sj = state_[j];
      const double dist3 = std::sqrt(std::pow(si.x_m - sj.x_m, 2.0) + std::pow(si.y_m - sj.y_m, 2.0) +
                                     std::pow(si.z_m - sj.z_m, 2.0));
      for (std::size_t k : {i, j}) res_.aircraft[k].min_distance_m = std::min(res_.aircraft[k].min_distance_m, dist3);
      if (std::fabs(si.z_m - sj.z_m) < model_.separation.vertical_m) {
        const double dh = horizontal_distance_m(si, sj);
        for (std::size_t k : {i, j}) res_.aircraft[k].min_separation_m = std::min(res_.aircraft[k].min_separation_m, dh);
      }
      if (!separated(model_.separation, si, sj)) {
        ++losses;
        ++res_.aircraft[i].separation_losses;
        ++res_.aircraft[j].separation_losses;
      }
    }
  }
  return losses;
}

SimResult Plant::finish(int steps_run) {
  SimResult res = res_;
  res.steps_run = steps_run;
  res.total_fuel_kg = 0;
  res.landed = res.exited = res.failed = 0;
  for (AircraftResult& r : res.aircraft) {
    if (r.outcome == Outcome::Flying) {
      r.outcome = Outcome::Failed;
      r.failure = "still flying at max_steps";
      r.finish_step = steps_run;
      r.time_in_tma_s = (steps_run - r.entry_step) * model_.dt_s;
    }
    res.total_fuel_kg += r.fuel_kg;
    res.landed += r.outcome == Outcome::Landed;
    res.exited += r.outcome == Outcome::Exited;
    if (r.outcome == Outcome::NotEntered) r.failure = "never entered (departure not released)";
    res.failed += r.outcome == Outcome::Failed || r.outcome == Outcome::NotEntered;
  }
  return res;
}

} // namespace tma
