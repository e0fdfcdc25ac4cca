#pragma once
/// @file rollout.hpp
/// @brief One disturbance sample of one particle: simulate every aircraft over the horizon,
/// check unary and binary constraints, score each aircraft (report Algorithm 1 lines
/// "disturb" to "weighting"). This is the body both backends run (ARCHITECTURE decision 1).
#include <cmath>

#include "aircraft_state.hpp"
#include "control_trig.hpp"
#include "costs/approach_profile.hpp"
#include "costs/approach_speed.hpp"
#include "costs/arrival_heading.hpp"
#include "costs/departure_altitude.hpp"
#include "costs/departure_bearing.hpp"
#include "costs/departure_energy.hpp"
#include "costs/departure_progress.hpp"
#include "costs/descent_angle.hpp"
#include "costs/fuel.hpp"
#include "costs/smoothness.hpp"
#include "costs/speed.hpp"
#include "dynamics.hpp"
#include "flight_envelope.hpp"
#include "hd.hpp"
#include "landing_envelope.hpp"
#include "objective.hpp"
#include "philox.hpp"
#include "problem.hpp"
#include "separation.hpp"
#include "separation_partners.hpp"
#include "smc_kernels.hpp"
#include "wind_disturbance.hpp"

namespace tma {

/// Per-aircraft outcome of one rollout.
struct RolloutAircraft {
  real total;          ///< J_T in [0, 1]
  unsigned violations; ///< UnaryViolation bits; kViolSeparation for a lost separation
  int landed_step;     ///< 1..H when it entered the landing envelope, else 0
  int feasible_steps;  ///< predicted steps flown before the first failed constraint (H: none)
  /// The closest it came to another aircraft over the horizon, as separation_level
  /// (separation.hpp): kSeparationLevels when separation always held.
  int closest_level;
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

/// Records a separation loss at predicted step k (0-based), `level` deep (separation_level).
TMA_HD inline void note_separation_loss(RolloutAircraft& out, int k, int level) {
  note_violations(out, kViolSeparation, k);
  if (level < out.closest_level) out.closest_level = level;
}

/// Whether the aircraft has left its envelope in this rollout: its trajectory is then
/// undefined (integrating on diverges, e.g. TAS through zero), so it is no longer stepped
/// or checked against others; its weight is zero anyway.
TMA_HD inline bool has_left_envelope(const RolloutAircraft& out) { return (out.violations & kViolUnary) != 0; }

/// One sample's share of the survival that ranks plans when none is feasible
/// (smc_kernels.hpp survival_of), in levels: kSeparationLevels + 1 for each predicted step
/// before the first failure, then the closest it came to another aircraft (0 ..
/// kSeparationLevels); and whether the plan left the envelope.
/// The steps before the first failure come first: in a receding horizon a loss far ahead
/// may still be resolved by later updates, one at the next step is flown. The closest
/// approach then tells apart plans whose first failure is as early: counting only the
/// steps, every plan of an aircraft that could not avoid a loss at its first step scored
/// 0 and the advice drifted at random; counting the separated steps after the loss, the
/// shortest loss won, which for two arrivals meeting head-on is flying straight at each
/// other (mixed scenario, cpu profile, seed 3, plant seed 103: 0.19 NM and 96 m apart).
TMA_HD inline int survival_steps(const RolloutAircraft& out) {
  return (kSeparationLevels + 1) * out.feasible_steps + out.closest_level;
}
TMA_HD inline double sample_survival(const RolloutAircraft& out) {
  return survival_of(survival_steps(out), has_left_envelope(out) ? 1 : 0);
}

/// The outcome before the first step: nothing failed, every step held.
TMA_HD inline RolloutAircraft fresh_rollout_aircraft(int horizon) {
  return RolloutAircraft{0.0f, 0u, 0, horizon, kSeparationLevels};
}

/// Floor of J_T before the log: a feasible plan never scores exactly zero weight.
constexpr double kMinRolloutScore = 1e-30;

/// What one sample adds to an aircraft's log-weight (report Algorithm 1 "weighting", in log
/// space: the weight is the product of the samples' J_T): log J_T, or -infinity where a
/// constraint failed (the weight is then zero for good).
TMA_HD inline double sample_log_weight(const RolloutAircraft& out) {
  if (out.violations != 0) return -INFINITY;
  return std::log(std::fmax(static_cast<double>(out.total), kMinRolloutScore));
}

/// Whether an aircraft takes part in this step's separation checks: still flying (not
/// landed at an earlier step) and inside its envelope.
TMA_HD inline bool checks_separation(bool landed_before, const RolloutAircraft& out) {
  return !landed_before && !has_left_envelope(out);
}

/// Step k of a particle's wind-free track for one aircraft: the AirStep (dynamics.hpp), the
/// configuration it was computed in, and the unary checks of the step (the control and the
/// state after it), which read only the height, airspeed and mass: the wind does not
/// change them.
/// 16-byte aligned (48 bytes): the GPU then writes and reads a step in three 16-byte
/// accesses instead of ten 4-byte ones.
struct alignas(16) AirTrackStep {
  AirStep air;
  AeroConfig config;
  unsigned envelope_violations;
  real smooth;  ///< the smoothness term of the step's control (wind-free too)
};

/// UnaryViolation bits of predicted step k: control c and the state s after the step.
TMA_HD inline unsigned step_envelope_violations(const ProblemView& pv, const PerformanceParams& perf,
                                                const AircraftTask& t, const Control& c, const AircraftState& s) {
  return check_control_envelope(task_envelope(pv.model.envelope, t), c) |
         check_state_envelope(task_state_envelope(pv.model.envelope, t), s, perf.oew_kg);
}

/// A sample's use of its particle's track (air_track): `steps` holds one AirTrackStep per
/// predicted step. The sample follows the track while its own (z, v, chi, m) is the
/// track's, i.e. every earlier step took the track's AirStep, and its configuration at this
/// step is the one the track assumed; from the first step where it is not, it computes its
/// own AirSteps for good.
struct TrackFollower {
  const AirTrackStep* steps = nullptr;
  bool following = true;
};

/// Optional outputs for the chosen plan (nullptr when not wanted).
struct RolloutRecord {
  AircraftState* trajectory = nullptr;  ///< [n_aircraft * H], state after each step
  CostBreakdown* costs = nullptr;       ///< [n_aircraft]
};

/// The smoothness term of predicted step k (0-based) of the aircraft whose controls start at
/// controls[at - k]: against the previous step's control, or at k = 0 against the control
/// flown now (none known: 1). Computed only where a smoothness weight is set.
TMA_HD inline real step_smoothness_score(const ProblemView& pv, const AircraftTask& t, const Control* controls, int at,
                                         int k) {
  const real w = t.role == Role::Arrival ? pv.model.arrival_weights.smoothness : pv.model.departure_weights.smoothness;
  if (w <= 0.0f) return 1.0f;
  if (k == 0 && t.has_previous == 0) return 1.0f;
  const Control from = k == 0 ? t.previous_control : controls[at - 1];
  return control_change_score(pv.model.smoothness, from, controls[at]);
}

/// Adds the per-step terms of one aircraft at predicted step j (1-based). The arrival
/// terms and the landing check share one flow-field sample; returns whether an arrival is
/// inside the landing envelope.
TMA_HD inline bool accumulate_step_terms(const ProblemView& pv, const AircraftTask& t,
                                         const AircraftState& s, int j, TermSums& sums) {
  const ModelSettings& m = pv.model;
  if (t.role == Role::Arrival) {
    const FlowSample flow = flow_sample_at(pv.arrival_runway, task_flow_field(m.flow, t), s.x_m, s.y_m);
    sums.a += arrival_heading_score(pv.arrival_runway, flow, s.chi_rad, m.scales.heading_rad);
    if (m.profile.enabled) {
      sums.b += profile_height_score(t.profile, flow.distance_m, s.z_m, m.profile.angle_scale_rad,
                                     m.profile.error_distance_max_m);
      if (m.arrival_weights.speed > 0.0f) {
        sums.c += profile_speed_score(t.profile, flow.distance_m, s.tas_mps, m.scales.speed_mps);
      }
    } else {
      sums.b += descent_angle_score(flow, s.z_m, m.landing.glide_rad, m.scales.descent_rad);
      if (m.arrival_weights.speed > 0.0f) {
        sums.c += approach_speed_score(m.approach_speed, m.landing.radius_m, flow.distance_m, s.tas_mps,
                                       m.scales.speed_mps);
      }
    }
    const bool landed = in_landing_envelope(m.landing, pv.arrival_runway, flow, s);
    sums.last_distance_m = landed ? -1.0f : flow.distance_m;
    return landed;
  }
  sums.a += departure_bearing_score(s.x_m, s.y_m, t.desired_bearing_rad);
  sums.b += departure_altitude_score(s.z_m, t.initial.z_m, t.target_alt_m, j, t.climb_reach_m,
                                     t.descent_reach_m);
  const EnvelopeLimits& e = m.envelope;
  sums.c += speed_score(s.tas_mps,
                        reachable_target_tas_mps(t.target_tas_mps, e.low_altitude_speed_limit,
                                                 e.low_altitude_tas_max_mps, e.low_altitude_ceiling_m, s.z_m),
                        m.scales.speed_mps);
  if (m.departure_fuel.net_of_energy) {
    sums.end_energy_m = capped_energy_height_m(s.z_m, s.tas_mps, t.target_alt_m, t.target_tas_mps);
  }
  // Once it has left, it stays left for the progress term (exit_distance_m < 0).
  if (m.departure_weights.progress > 0.0f && !(sums.last_distance_m < 0.0f)) {
    sums.last_distance_m = exit_distance_m(s.x_m, s.y_m, t.desired_bearing_rad, m.tma_radius_m);
  }
  return false;
}

/// The body of the aircraft loop: predicted step k (0-based) of aircraft i, at time t_s,
/// under the realisation whose node values are wind_u / wind_v (nullptr: the nominal wind;
/// wind_at_nodes). `trig` holds control_trig of each control, laid out as `controls`
/// (nullptr: computed here). With a `track`, the wind-free part of the step is taken from
/// it while the sample follows it (TrackFollower). The CPU calls it through rollout_sample
/// without a track; the GPU's rollout kernel calls it for one thread's aircraft with one.
TMA_HD inline void rollout_aircraft_step(const ProblemView& pv, int i, int k, const Control* controls,
                                         const ControlTrig* trig, const real* wind_u, const real* wind_v,
                                         real t_s, bool landed_before, AircraftState& s, TermSums& sums,
                                         RolloutAircraft& out, TrackFollower* track = nullptr) {
  const AircraftTask& t = pv.tasks[i];
  if (landed_before) {  // report 3.10: a landed arrival scores 1 for the rest
    sums.a += 1.0f;
    sums.b += 1.0f;
    sums.c += 1.0f;
    sums.smooth += 1.0f;
    return;
  }
  if (has_left_envelope(out)) return;
  const PerformanceParams& perf = pv.perf[t.perf_index];
  const int at = i * pv.model.horizon + k;
  const Wind w = wind_at_nodes(pv.wind, wind_u, wind_v, s.x_m, s.y_m, s.z_m, t_s);
  const AeroConfig cfg = aero_config_for(pv.model.approach, t.role, pv.arrival_runway, s);
  if (track != nullptr && track->following && track->steps[k].config == cfg) {
    const AirTrackStep& on = track->steps[k];
    const StepResult r = step_with_wind(s, on.air, w, pv.model.dt_s);
    s = r.next;
    sums.burn_kg += r.fuel_kg;
    sums.smooth += on.smooth;
    note_violations(out, on.envelope_violations, k);
  } else {  // off the track: the control and its trigonometry are needed only here
    const Control c = controls[at];
    sums.smooth += step_smoothness_score(pv, t, controls, at, k);
    const ControlTrig ct = trig != nullptr ? trig[at] : control_trig(c);
    const AirStep air = step_air(perf, cfg, s, c, ct, pv.model.dt_s);
    if (track != nullptr) track->following = false;
    const StepResult r = step_with_wind(s, air, w, pv.model.dt_s);
    s = r.next;
    sums.burn_kg += r.fuel_kg;
    note_violations(out, step_envelope_violations(pv, perf, t, c, s), k);
  }
  const bool in_envelope = accumulate_step_terms(pv, t, s, k + 1, sums);
  if (in_envelope && out.landed_step == 0) out.landed_step = k + 1;
}

/// J_T of aircraft i from its sums over the horizon (SPEC E2, E3).
TMA_HD inline CostBreakdown rollout_aircraft_costs(const ProblemView& pv, int i, const TermSums& sums) {
  const AircraftTask& t = pv.tasks[i];
  const real horizon_s = static_cast<real>(pv.model.horizon) * pv.model.dt_s;
  if (t.role != Role::Arrival) {
    const real burn_kg = pv.model.departure_fuel.net_of_energy
                             ? net_of_energy_burn_kg(sums.burn_kg, t.start_energy_m, sums.end_energy_m,
                                                     t.fuel_per_energy_kg_per_m)
                             : sums.burn_kg;
    const real fuel_term = fuel_score(burn_kg, t.fuel_max_kg);
    const real progress = pv.model.departure_weights.progress > 0.0f
                              ? exit_progress_score(t.start_distance_m, sums.last_distance_m, t.target_tas_mps,
                                                    horizon_s)
                              : 0.0f;
    return departure_objective(pv.model.departure_weights, sums, pv.model.horizon, fuel_term, progress);
  }
  const real progress = pv.model.arrival_weights.progress > 0.0f
                            ? progress_score(t.profile, t.start_distance_m, sums.last_distance_m, horizon_s)
                            : 0.0f;
  return arrival_objective(pv.model.arrival_weights, sums, pv.model.horizon, fuel_score(sums.burn_kg, t.fuel_max_kg),
                           progress);
}

/// The wind-free track of aircraft i under `controls` (trig as for rollout_aircraft_step):
/// its AirSteps along the nominal-wind trajectory, each in the configuration the nominal
/// trajectory flies at that step. A sample of the particle follows it as long as its own
/// configuration agrees (only an arrival near the runway and slow can differ), so it is
/// computed once per particle and aircraft instead of once per sample. The track runs on
/// past a failed constraint: a sample that follows it fails at the same step and stops.
TMA_HD inline void air_track(const ProblemView& pv, int i, const Control* controls, const ControlTrig* trig,
                             AirTrackStep* steps) {
  // The task and performance by value, and one store of each step: on the GPU a store
  // through `steps` may alias anything read through a pointer, which would otherwise be
  // read again from memory after every field written.
  const AircraftTask t = pv.tasks[i];
  const PerformanceParams perf = pv.perf[t.perf_index];
  const real dt = pv.model.dt_s;
  AircraftState s = t.initial;
  for (int k = 0; k < pv.model.horizon; ++k) {
    const int at = i * pv.model.horizon + k;
    const Control c = controls[at];
    const ControlTrig ct = trig != nullptr ? trig[at] : control_trig(c);
    const real t_s = pv.start_time_s + static_cast<real>(k) * dt;
    const Wind w = wind_nominal_at(pv.wind.nominal, s.z_m, t_s);
    AirTrackStep step;
    step.config = aero_config_for(pv.model.approach, t.role, pv.arrival_runway, s);
    step.air = step_air(perf, step.config, s, c, ct, dt);
    s = step_with_wind(s, step.air, w, dt).next;
    step.envelope_violations = step_envelope_violations(pv, perf, t, c, s);
    step.smooth = step_smoothness_score(pv, t, controls, at, k);
    steps[k] = step;
  }
}

/// Runs one sample. `controls` holds n_aircraft * H controls, aircraft-major, and `trig`
/// their control_trig in the same layout (nullptr: computed per step); `tracks` likewise
/// each aircraft's air_track (nullptr: every step computed here). `rng` drives the
/// disturbance; pass nullptr for the nominal (forecast-only) trajectory.
TMA_HD inline void rollout_sample(const ProblemView& pv, const Control* controls, RngStream* rng,
                                  RolloutAircraft* out, RolloutRecord record = RolloutRecord{},
                                  const ControlTrig* trig = nullptr, const AirTrackStep* tracks = nullptr) {
  const int n = pv.n_aircraft;
  const int h = pv.model.horizon;
  const real dt = pv.model.dt_s;
  AircraftState s[kMaxAircraft];
  TermSums sums[kMaxAircraft];
  bool landed_before[kMaxAircraft];
  TrackFollower follow[kMaxAircraft];
  for (int i = 0; i < n; ++i) {
    follow[i].steps = tracks != nullptr ? tracks + i * h : nullptr;
    s[i] = pv.tasks[i].initial;
    sums[i] = TermSums{};
    landed_before[i] = false;
    out[i] = fresh_rollout_aircraft(h);
  }
  WindState ws;
  for (int k = 0; k < h; ++k) {
    if (rng != nullptr) wind_step(pv.wind, k == 0, *rng, ws);
    const real t_s = pv.start_time_s + static_cast<real>(k) * dt;  // start of predicted step k+1
    for (int i = 0; i < n; ++i) {
      rollout_aircraft_step(pv, i, k, controls, trig, rng != nullptr ? ws.u_mps : nullptr,
                            rng != nullptr ? ws.v_mps : nullptr, t_s, landed_before[i], s[i], sums[i], out[i],
                            tracks != nullptr ? &follow[i] : nullptr);
      if (record.trajectory != nullptr && !landed_before[i]) record.trajectory[i * h + k] = s[i];
    }
    // Binary constraints among aircraft still flying at this step (report eq. avoidance):
    // a loss zeroes both aircraft's weights.
    const SeparationMinima planning = planning_minima(pv.model.separation);
    for (int i = 0; i < n; ++i) {
      if (!checks_separation(landed_before[i], out[i])) continue;
      for (int j = i + 1; j < n; ++j) {
        if (!checks_pair(pv, i, j) || !checks_separation(landed_before[j], out[j])) continue;
        if (!separated(planning, s[i], s[j])) {
          const int level = separation_level(planning, s[i], s[j]);
          note_separation_loss(out[i], k, level);
          note_separation_loss(out[j], k, level);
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
