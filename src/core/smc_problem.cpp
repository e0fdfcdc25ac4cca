#include "smc_problem.hpp"

#include <cmath>

#include "fuel_flow.hpp"
#include "thrust.hpp"

namespace tma {

void prepare_tasks(SmcProblem& problem) {
  const ModelSettings& m = problem.model;
  for (AircraftTask& t : problem.tasks) {
    const PerformanceParams& p = problem.perf.at(static_cast<std::size_t>(t.perf_index));
    const ThrustLimits lim = thrust_limits(p, t.initial.tas_mps, t.initial.z_m);
    t.fuel_max_kg = static_cast<real>(m.horizon) * m.dt_s * fuel_flow_kgps(p, lim.max_n);
    const real v_max = m.envelope.tas_max_mps;
    t.climb_reach_m = m.dt_s * v_max * std::sin(m.envelope.climb_max_rad);
    t.descent_reach_m = m.dt_s * v_max * std::sin(-m.envelope.climb_min_rad);
  }
}

} // namespace tma
