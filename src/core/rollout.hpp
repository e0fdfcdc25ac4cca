#pragma once
/// @file rollout.hpp
/// @brief One disturbance sample of one particle: simulate every aircraft over the horizon,
/// check unary and binary constraints, score each aircraft (report Algorithm 1 lines
/// "disturb" to "weighting"). This is the body both backends run (ARCHITECTURE decision 1).
#include <cmath>

#include "aircraft_state.hpp"
#include "control_trig.hpp"
#include "costs/approach_speed.hpp"
#include "costs/arrival_heading.hpp"
#include "costs/departure_altitude.hpp"
#include "costs/departure_bearing.hpp"
#include "costs/descent_angle.hpp"
#include "costs/fuel.hpp"
#include "costs/speed.hpp"
#include "dynamics.hpp"
#include "flight_envelope.hpp"
#include "hd.hpp"
#include "landing_envelope.hpp"
#include "objective.hpp"
#include "philox.hpp"
#include "problem.hpp"
#include "separation.hpp"
#include "wind_disturbance.hpp"

namespace tma {

/// Per-aircraft outcome of one rollout.
struct RolloutAircraft {
  real total;          ///< J_T in [0, 1]
  unsigned violations; ///< UnaryViolation bits; kViolSeparation for a lost separation
  int landed_step;     ///< 1..H when it entered the landing envelope, else 0
  int feasible_steps;  ///< predicted steps flown before the first failed constraint (H: none)
};

/// Separation loss bit, beside the unary bits of flight_envelope.hpp.
constexpr unsigned kViolSeparation = 1u << 4;

/// Records failed constraints found at predicted step k (0-based); the first failure fixes
/// how many steps the plan held (the survival that ranks plans when none is feasible).
TMA_HD inline void note_violations(RolloutAircraft& out, unsigned bits, int k) {
  if (bits == 0) return;
  if (out.violations == 0) out.feasible_steps = k;
  out.violations |= bits;
}

/// Whether the aircraft has left its envelope in this rollout: its trajectory is then
/// undefined (integrating on diverges, e.g. TAS through zero), so it is no longer stepped
/// or checked against others; its weight is zero anyway.
TMA_HD inline bool has_left_envelope(const RolloutAircraft& out) { return (out.violations & kViolUnary) != 0; }

/// Optional outputs for the chosen plan (nullptr when not wanted).
struct RolloutRecord {
  AircraftState* trajectory = nullptr;  ///< [n_aircraft * H], state after each step
  CostBreakdown* costs = nullptr;       ///< [n_aircraft]
};

/// Adds the per-step terms of one aircraft at predicted step j (1-based). The arrival
/// terms and the landing check share one flow-field sample; returns whether an arrival is
/// inside the landing envelope.
TMA_HD inline bool accumulate_step_terms(const ProblemView& pv, const AircraftTask& t,
                                         const AircraftState& s, int j, TermSums& sums) {
  const ModelSettings& m = pv.model;
  if (t.role == Role::Arrival) {
    const FlowSample flow = flow_sample_at(pv.arrival_runway, m.flow.max_radius_m, s.x_m, s.y_m);
    sums.a += arrival_heading_score(pv.arrival_runway, flow, s.chi_rad);
    sums.b += descent_angle_score(flow, s.z_m, m.landing.glide_rad, m.scales.descent_rad);
    if (m.arrival_weights.speed > 0.0f) {
      sums.c += approach_speed_score(m.approach_speed, m.landing.radius_m, flow.distance_m, s.tas_mps,
                                     m.scales.speed_mps);
    }
    return in_landing_envelope(m.landing, pv.arrival_runway, flow, s);
  }
  sums.a += departure_bearing_score(s.x_m, s.y_m, t.desired_bearing_rad);
  sums.b += departure_altitude_score(s.z_m, t.initial.z_m, t.target_alt_m, j, t.climb_reach_m,
                                     t.descent_reach_m);
  sums.c += speed_score(s.tas_mps, t.target_tas_mps, m.scales.speed_mps);
  return false;
}

/// The body of the aircraft loop: predicted step k (0-based) of aircraft i, at time t_s,
/// under the realisation `ws` (nullptr: the nominal wind). `trig` holds control_trig of
/// each control, laid out as `controls` (nullptr: computed here). Both backends call it
/// through rollout_sample.
TMA_HD inline void rollout_aircraft_step(const ProblemView& pv, int i, int k, const Control* controls,
                                         const ControlTrig* trig, const WindState* ws, real t_s,
                                         bool landed_before, AircraftState& s, TermSums& sums,
                                         RolloutAircraft& out) {
  const AircraftTask& t = pv.tasks[i];
  if (landed_before) {  // report 3.10: a landed arrival scores 1 for the rest
    sums.a += 1.0f;
    sums.b += 1.0f;
    sums.c += 1.0f;
    return;
  }
  if (has_left_envelope(out)) return;
  const PerformanceParams& perf = pv.perf[t.perf_index];
  const int at = i * pv.model.horizon + k;
  const Control c = controls[at];
  const ControlTrig ct = trig != nullptr ? trig[at] : control_trig(c);
  const Wind w = ws != nullptr ? wind_at(pv.wind, *ws, s.x_m, s.y_m, s.z_m, t_s)
                               : wind_nominal_at(pv.wind.nominal, s.z_m, t_s);
  const AeroConfig cfg = aero_config_for(pv.model.approach, t.role, pv.arrival_runway, s);
  const StepResult r = step_dynamics(perf, cfg, s, c, ct, w, pv.model.dt_s);
  s = r.next;
  sums.burn_kg += r.fuel_kg;
  note_violations(out, check_control_envelope(pv.model.envelope, c) | check_state_envelope(pv.model.envelope, s, perf.oew_kg),
                  k);
  const bool in_envelope = accumulate_step_terms(pv, t, s, k + 1, sums);
  if (in_envelope && out.landed_step == 0) out.landed_step = k + 1;
}

/// J_T of aircraft i from its sums over the horizon (SPEC E2, E3).
TMA_HD inline CostBreakdown rollout_aircraft_costs(const ProblemView& pv, int i, const TermSums& sums) {
  const AircraftTask& t = pv.tasks[i];
  const real fuel_term = fuel_score(sums.burn_kg, t.fuel_max_kg);
  return t.role == Role::Arrival ? arrival_objective(pv.model.arrival_weights, sums, pv.model.horizon, fuel_term)
                                 : departure_objective(pv.model.departure_weights, sums, pv.model.horizon, fuel_term);
}

/// Runs one sample. `controls` holds n_aircraft * H controls, aircraft-major, and `trig`
/// their control_trig in the same layout (nullptr: computed per step). `rng` drives the
/// disturbance; pass nullptr for the nominal (forecast-only) trajectory.
TMA_HD inline void rollout_sample(const ProblemView& pv, const Control* controls, RngStream* rng,
                                  RolloutAircraft* out, RolloutRecord record = RolloutRecord{},
                                  const ControlTrig* trig = nullptr) {
  const int n = pv.n_aircraft;
  const int h = pv.model.horizon;
  const real dt = pv.model.dt_s;
  AircraftState s[kMaxAircraft];
  TermSums sums[kMaxAircraft];
  bool landed_before[kMaxAircraft];
  for (int i = 0; i < n; ++i) {
    s[i] = pv.tasks[i].initial;
    sums[i] = TermSums{};
    landed_before[i] = false;
    out[i].violations = 0;
    out[i].landed_step = 0;
    out[i].feasible_steps = h;
  }
  WindState ws;
  for (int k = 0; k < h; ++k) {
    if (rng != nullptr) {
      if (k == 0) wind_begin(pv.wind, *rng, ws);
      else wind_advance(pv.wind, *rng, ws);
    }
    const real t_s = pv.start_time_s + static_cast<real>(k) * dt;  // start of predicted step k+1
    for (int i = 0; i < n; ++i) {
      rollout_aircraft_step(pv, i, k, controls, trig, rng != nullptr ? &ws : nullptr, t_s, landed_before[i], s[i],
                            sums[i], out[i]);
      if (record.trajectory != nullptr && !landed_before[i]) record.trajectory[i * h + k] = s[i];
    }
    // Binary constraints among aircraft still flying at this step (report eq. avoidance):
    // a loss zeroes both aircraft's weights.
    const SeparationMinima planning = planning_minima(pv.model.separation);
    for (int i = 0; i < n; ++i) {
      if (landed_before[i] || has_left_envelope(out[i])) continue;
      for (int j = i + 1; j < n; ++j) {
        if (landed_before[j] || has_left_envelope(out[j])) continue;
        if (!separated(planning, s[i], s[j])) {
          note_violations(out[i], kViolSeparation, k);
          note_violations(out[j], kViolSeparation, k);
        }
      }
    }
    for (int i = 0; i < n; ++i) {
      if (out[i].landed_step != 0) landed_before[i] = true;
      if (landed_before[i] && record.trajectory != nullptr && out[i].landed_step != k + 1) {
        record.trajectory[i * h + k] = s[i];  // a landed aircraft stays where it landed
      }
    }
  }
  for (int i = 0; i < n; ++i) {
    const CostBreakdown c = rollout_aircraft_costs(pv, i, sums[i]);
    out[i].total = c.total;
    if (record.costs != nullptr) record.costs[i] = c;
  }
}

} // namespace tma
