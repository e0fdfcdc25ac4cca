#include "smc_problem.hpp"

#include <cmath>

#include "control_trig.hpp"
#include "costs/approach_profile.hpp"
#include "costs/departure_energy.hpp"
#include "costs/departure_progress.hpp"
#include "dynamics.hpp"
#include "flow_field.hpp"
#include "fuel_flow.hpp"
#include "path_stretch.hpp"
#include "separation_culling.hpp"
#include "thrust.hpp"

namespace tma {

real idle_level_decel_distance_m(const PerformanceParams& perf, const ModelSettings& m, real z_m, real from_tas_mps,
                                 real to_tas_mps, real mass_kg) {
  AircraftState s;
  s.z_m = z_m;
  s.tas_mps = from_tas_mps;
  s.mass_kg = mass_kg;
  const Control idle{0.0f, 0.0f, 0.0f};
  const ControlTrig trig = control_trig(idle);
  constexpr real kDt = 1.0f;
  real distance = 0.0f;
  // At most 15 minutes: a type whose drag cannot slow it is given that much and no more.
  for (int k = 0; k < 900 && s.tas_mps > to_tas_mps; ++k) {
    // The configuration the plant flies there (aero_config_for): inside the approach
    // distance by construction, so flaps below tas_below and the gear below gear_below.
    AeroConfig cfg = AeroConfig::Clean;
    if (s.tas_mps < m.approach.tas_below_mps) {
      cfg = z_m < m.approach.gear_below_m ? AeroConfig::ApproachGearDown : AeroConfig::Approach;
    }
    const AirStep a = step_air(perf, cfg, s, idle, trig, kDt);
    distance += kDt * 0.5f * (s.tas_mps + a.tas_mps);
    s.tas_mps = a.tas_mps;
    s.mass_kg = a.mass_kg;
  }
  return distance;
}

ApproachProfile approach_profile_for(const PerformanceParams& perf, const ModelSettings& m,
                                     const AircraftState& now) {
  // From `now` only the mass: the profile is the type's, not the moment's.
  ApproachProfile p;
  p.gate_m = m.landing.radius_m;
  p.glide_tan = std::tan(m.landing.glide_rad);
  p.gate_z_m = p.glide_tan * p.gate_m;
  p.gate_tas_mps = m.approach_speed.gate_tas_mps;
  // The nominal entry speed, not the speed flown now: a profile drawn from the speed now
  // runs away (faster -> a longer level segment -> a lower profile -> a steeper descent at
  // idle -> faster; seen in the reference pilot, 138 m/s and under the floor at the gate).
  p.entry_tas_mps = std::fmax(m.approach_speed.entry_tas_mps, p.gate_tas_mps);
  // The idle descent angle at the entry speed, clean, halfway up a TMA: sin(gamma) =
  // (T_idle - D) / (m g), the along-track acceleration of level idle flight over g.
  AircraftState mid;
  mid.z_m = 1500.0f;
  mid.tas_mps = p.entry_tas_mps;
  mid.mass_kg = now.mass_kg;
  const real accel = level_acceleration_mps2(perf, AeroConfig::Clean, mid, 0.0f);
  const real sin_idle = std::fmin(std::fmax(-accel / 9.80665f, 0.01f), std::sin(-m.envelope.climb_min_rad));
  p.descent_tan = std::fmin(std::tan(std::asin(m.profile.descent_fraction * sin_idle)), p.glide_tan);
  p.stretch_descent_tan = p.descent_tan;
  const real brakes = m.envelope.arrival_speed_brake_max;
  if (brakes > 0.0f) {
    const real braked = level_acceleration_mps2(perf, AeroConfig::Clean, mid, -brakes);
    const real sin_braked = std::fmin(std::fmax(-braked / 9.80665f, sin_idle), std::sin(-m.envelope.climb_min_rad));
    p.stretch_descent_tan = std::fmax(std::tan(std::asin(m.profile.descent_fraction * sin_braked)), p.descent_tan);
  }
  p.decel_m = m.profile.decel_margin *
              idle_level_decel_distance_m(perf, m, p.gate_z_m, p.entry_tas_mps, p.gate_tas_mps, now.mass_kg);
  return p;
}

void prepare_tasks(SmcProblem& problem) {
  const ModelSettings& m = problem.model;
  for (std::size_t i = 0; i < problem.tasks.size(); ++i) {
    AircraftTask& t = problem.tasks[i];
    const real sequence_distance_m = i < problem.sequence_distance_m.size() ? problem.sequence_distance_m[i] : 0.0f;
    const PerformanceParams& p = problem.perf.at(static_cast<std::size_t>(t.perf_index));
    const ThrustLimits lim = thrust_limits(p, t.initial.tas_mps, t.initial.z_m);
    t.fuel_max_kg = static_cast<real>(m.horizon) * m.dt_s * fuel_flow_kgps(p, lim.max_n);
    const real v_max = m.envelope.tas_max_mps;
    t.climb_reach_m = m.dt_s * v_max * std::sin(m.envelope.climb_max_rad);
    t.descent_reach_m = m.dt_s * v_max * std::sin(-m.envelope.climb_min_rad);
    if (t.role == Role::Departure && m.departure_fuel.net_of_energy) {
      // What a metre of energy height costs at full thrust, drag aside (departure_energy.hpp).
      const real v = std::fmax(t.initial.tas_mps, 1.0f);
      t.fuel_per_energy_kg_per_m = lim.max_n > 1.0f ? t.initial.mass_kg * 9.80665f * fuel_flow_kgps(p, lim.max_n) /
                                                          (lim.max_n * v)
                                                    : 0.0f;
      t.start_energy_m = capped_energy_height_m(t.initial.z_m, t.initial.tas_mps, t.target_alt_m, t.target_tas_mps);
    }
    if (t.role == Role::Departure) {
      t.start_distance_m = exit_distance_m(t.initial.x_m, t.initial.y_m, t.desired_bearing_rad, m.tma_radius_m);
    }
    if (t.role == Role::Arrival && m.profile.enabled) {
      t.profile = approach_profile_for(p, m, t.initial);
      const RunwayFrame& rwy = problem.arrival_runway;
      t.join_extension_m = join_extension_m(to_runway_frame(rwy, t.initial.x_m, t.initial.y_m),
                                            to_runway_heading(rwy, t.initial.chi_rad), t.initial.z_m,
                                            t.initial.tas_mps, t.profile, m.flow,
                                            join_limit_m(rwy, m.tma_radius_m, m.flow.turn_radius_m),
                                            sequence_distance_m);
      t.start_distance_m =
          flow_sample_at(rwy, task_flow_field(m.flow, t), t.initial.x_m, t.initial.y_m).distance_m;
      // Far below its profile (a missed approach, a long wait for traffic), an arrival may
      // climb back: without it, one that went round low could never rejoin the profile and
      // was pressed into the floor by traffic (mixed scenario, 3 seeds of 10).
      t.climb_recovery = t.initial.z_m < profile_height_m(t.profile, t.start_distance_m) - m.profile.recovery_below_m;
    }
  }
  cull_separation_pairs(problem);  // after climb_recovery: it widens the climb limit the bounds use
}

} // namespace tma
