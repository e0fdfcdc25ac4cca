#include "advisory_builder.hpp"

#include <algorithm>
#include <cmath>

#include "adapters/dds/heading_conversion.hpp"
#include "core/drag.hpp"
#include "core/dynamics.hpp"
#include "core/thrust.hpp"
#include "core/wind_nominal.hpp"

namespace tma::service {

namespace {

constexpr double kMpsToFpm = 60.0 / 0.3048;

}  // namespace

AdvisoryBuilder::AdvisoryBuilder(const ModelSettings& model, std::vector<PerformanceParams> perf_table,
                                 RunwayFrame arrival_runway, std::string arrival_runway_name, const WindSettings& wind)
    : model_(model), perf_(std::move(perf_table)), arrival_rwy_(arrival_runway),
      arrival_runway_name_(std::move(arrival_runway_name)), wind_(wind, model) {}

const PerformanceParams& AdvisoryBuilder::perf(const Track& t) const {
  return perf_.at(static_cast<std::size_t>(t.type.perf_index));
}

dds::AdvisoryMessage AdvisoryBuilder::common(const Track& t, std::uint32_t update) const {
  dds::AdvisoryMessage a;
  a.id = t.id;
  a.callsign = t.callsign;
  a.update = update;
  a.valid_from_s = t.time_s;
  a.step_s = model_.dt_s;
  a.performance_type = t.type.model_type;
  a.flags.input_rejected = t.rejected_since_taken;
  a.flags.surrogate_type = t.type.surrogate;
  a.flags.coasted = t.coasting;
  return a;
}

void AdvisoryBuilder::fill_steps(dds::AdvisoryMessage& a, const Track& t, const std::vector<Control>& controls,
                                 const std::vector<AircraftState>& predicted) const {
  const PerformanceParams& p = perf(t);
  const std::size_t h = std::min(controls.size(), predicted.size());
  for (std::size_t k = 0; k < h; ++k) {
    const AircraftState& from = k == 0 ? t.state : predicted[k - 1];
    dds::PlanStepMessage s;
    s.time_s = t.time_s + static_cast<double>(k + 1) * model_.dt_s;
    s.control = controls[k];
    s.thrust_n = thrust_from_throttle(thrust_limits(p, from.tas_mps, from.z_m), engine_throttle(controls[k]));
    s.state = predicted[k];
    a.trajectory.push_back(s);
  }
  if (a.trajectory.empty()) return;
  // What a controller would say for the next interval: where the plan has the aircraft at its
  // end, and the rate it climbs or descends at meanwhile.
  const dds::PlanStepMessage& first = a.trajectory.front();
  a.terms.heading_deg = dds::chi_to_compass_deg(first.state.chi_rad);
  a.terms.altitude_ft = first.state.z_m / kFtToM;
  a.terms.speed_kt = first.state.tas_mps / kKtToMps;
  a.terms.vertical_rate_fpm = t.state.tas_mps * std::sin(first.control.climb_rad) * kMpsToFpm;
}

dds::AdvisoryMessage AdvisoryBuilder::solved(const Track& t, const AircraftPlan& plan, std::uint32_t update,
                                             const UpdateResult& result) const {
  dds::AdvisoryMessage a = common(t, update);
  a.plan_source = dds::PlanSource::Solved;
  fill_steps(a, t, plan.controls, plan.predicted);
  a.costs = plan.costs;
  a.flags.no_feasible_plan = !plan.feasible;
  a.flags.stopped_early = result.stopped_early;
  a.iterations = result.iterations_done;
  if (plan.sequence) {
    const SequenceSlot& s = *plan.sequence;
    a.landing.number = s.number;
    a.landing.runway = arrival_runway_name_;
    a.landing.threshold_time_s = t.time_s + static_cast<double>(s.target_s);
    a.landing.delay_s = std::max(0.0, static_cast<double>(s.target_s - s.eta_s));
    a.landing.wake_category = wake_category_name(s.wake)[0];
    a.landing.priority = s.priority;
  }
  return a;
}

dds::AdvisoryMessage AdvisoryBuilder::fallback(const Track& t, const std::vector<Control>& controls,
                                               dds::PlanSource source, std::uint32_t update) const {
  dds::AdvisoryMessage a = common(t, update);
  a.plan_source = source;
  a.flags.fallback = true;
  // Predicted with the forecast wind only: a fallback has no optimiser behind it.
  const WindModel wind = wind_.view();
  const PerformanceParams& p = perf(t);
  std::vector<AircraftState> predicted;
  AircraftState s = t.state;
  for (std::size_t k = 0; k < controls.size(); ++k) {
    const real time_s = static_cast<real>(update + k) * model_.dt_s;
    const Wind w = wind_nominal_at(wind.nominal, s.z_m, time_s);
    const AeroConfig cfg = aero_config_for(model_.approach, t.role, arrival_rwy_, s);
    s = step_dynamics(p, cfg, s, controls[k], w, model_.dt_s).next;
    predicted.push_back(s);
  }
  fill_steps(a, t, controls, predicted);
  return a;
}

AircraftState AdvisoryBuilder::dead_reckoned(const Track& t, double gap_s, std::uint32_t update,
                                            const std::optional<std::vector<Control>>& flown) const {
  const WindModel wind = wind_.view();
  const std::vector<Control> controls = flown && !flown->empty() ? *flown : hold(t);
  AircraftState s = t.state;
  double left_s = gap_s;
  const double update_time_s = static_cast<double>(update) * static_cast<double>(model_.dt_s);
  // One model step at a time, as the plant and the prediction fly: a turn is a turn. Each
  // step in the forecast of its own time (the gap ends at the update's time).
  for (std::size_t j = 0; left_s > 1e-6; ++j) {
    const real dt = static_cast<real>(std::min(left_s, static_cast<double>(model_.dt_s)));
    const Wind w = wind_nominal_at(wind.nominal, s.z_m, static_cast<real>(update_time_s - left_s));
    const AeroConfig cfg = aero_config_for(model_.approach, t.role, arrival_rwy_, s);
    s = step_dynamics(perf(t), cfg, s, controls[std::min(j, controls.size() - 1)], w, dt).next;
    left_s -= static_cast<double>(dt);
  }
  return s;
}

std::vector<Control> AdvisoryBuilder::hold(const Track& t) const {
  const PerformanceParams& p = perf(t);
  const AircraftState& s = t.state;
  const AeroConfig cfg = aero_config_for(model_.approach, t.role, arrival_rwy_, s);
  const ThrustLimits lim = thrust_limits(p, s.tas_mps, s.z_m);
  const real drag = drag_n(p, cfg, s.mass_kg, s.tas_mps, s.z_m, 0.0f, 0.0f);
  const real span = lim.max_n - lim.idle_n;
  const real throttle = span > 0.0f ? std::clamp((drag - lim.idle_n) / span, 0.0f, 1.0f) : 0.0f;
  return std::vector<Control>(static_cast<std::size_t>(model_.horizon), Control{throttle, 0.0f, 0.0f});
}

} // namespace tma::service
