#pragma once
// Small problems shared by the core tests.
#include "core/performance.hpp"
#include "core/smc_problem.hpp"

namespace tma {

/// One A320 departure in calm air at 2,000 m and 150 m/s, 3 km east of the ARP, heading
/// and bound west, climbing to 11,000 m; no 250 kt rule.
inline SmcProblem calm_departure_problem(int horizon = ModelSettings{}.horizon) {
  SmcProblem p;
  p.perf = {a320_performance()};
  p.model.horizon = horizon;
  p.model.envelope.low_altitude_speed_limit = false;
  AircraftTask t;
  t.role = Role::Departure;
  t.initial.x_m = -3000, t.initial.z_m = 2000, t.initial.tas_mps = 150, t.initial.chi_rad = kPi;
  t.initial.mass_kg = 70000;
  t.desired_bearing_rad = kPi;
  t.target_alt_m = 11000;
  p.tasks = {t};
  prepare_tasks(p);
  return p;
}

}  // namespace tma
