#include "scenario_problem.hpp"

#include <algorithm>

#include "core/performance.hpp"

namespace tma::config {

SmcProblem scenario_problem(const ScenarioConfig& sc, const ModelSettings& model, int n) {
  SmcProblem p;
  p.model = model;
  p.model.tma_radius_m = sc.airport.tma_radius_m;
  p.perf = {a320_performance()};
  p.arrival_runway = sc.airport.runway(sc.airport.arrival_runway).frame();
  p.wind = WindField(sc.wind, p.model);
  const int count = std::min(n, static_cast<int>(sc.scenario.aircraft.size()));
  for (int i = 0; i < count; ++i) {
    const ScenarioAircraft& a = sc.scenario.aircraft.at(static_cast<std::size_t>(i));
    AircraftTask t;
    t.initial = a.initial;
    t.role = a.role;
    t.desired_bearing_rad = a.desired_bearing_rad;
    t.target_alt_m = a.target_alt_m;
    t.target_tas_mps = a.target_tas_mps;
    p.tasks.push_back(t);
  }
  prepare_tasks(p);
  return p;
}

} // namespace tma::config
