#include "advisory_conversion.hpp"

#include <algorithm>
#include <cstdint>

#include "bounds_check.hpp"
#include "heading_conversion.hpp"
#include "real_conversion.hpp"

namespace tma::dds {

namespace {

/// A value the IDL declares in [0, 1] (throttle, cost terms): clamped there, NaN as 0 (the
/// worst), so no reader ever sees one outside (a departure above its target altitude made
/// costs.altitude slightly negative, issue 22).
double unit_interval(double v) { return v >= 0.0 ? std::min(v, 1.0) : 0.0; }

tma_idl::PlanControl to_idl_control(const Control& c, double thrust_n) {
  tma_idl::PlanControl p;
  p.throttle(unit_interval(engine_throttle(c)));
  p.thrust_n(thrust_n);
  p.bank_rad(c.bank_rad);
  p.climb_rad(c.climb_rad);
  p.speed_brake(unit_interval(speed_brake_deployed(c)));
  return p;
}

/// The core's one-number form (Control: a throttle below 0 is the speed brakes at idle).
Control from_idl_control(const tma_idl::PlanControl& p) {
  const double throttle = p.speed_brake() > 0.0 ? -unit_interval(p.speed_brake()) : p.throttle();
  return Control{to_real(throttle), to_real(p.bank_rad()), to_real(p.climb_rad())};
}

tma_idl::PlanSource to_idl_source(PlanSource s) {
  switch (s) {
    case PlanSource::Solved: return tma_idl::PLAN_SOLVED;
    case PlanSource::Shifted: return tma_idl::PLAN_SHIFTED;
    case PlanSource::Hold: return tma_idl::PLAN_HOLD;
  }
  return tma_idl::PLAN_HOLD;
}

tma_idl::LandingPriority to_idl_priority(SequencePriority p) {
  switch (p) {
    case SequencePriority::None: return tma_idl::PRIORITY_NONE;
    case SequencePriority::LowFuel: return tma_idl::PRIORITY_LOW_FUEL;
    case SequencePriority::Emergency: return tma_idl::PRIORITY_EMERGENCY;
  }
  return tma_idl::PRIORITY_NONE;
}

SequencePriority from_idl_priority(tma_idl::LandingPriority p) {
  switch (p) {
    case tma_idl::PRIORITY_LOW_FUEL: return SequencePriority::LowFuel;
    case tma_idl::PRIORITY_EMERGENCY: return SequencePriority::Emergency;
    default: return SequencePriority::None;
  }
}

PlanSource from_idl_source(tma_idl::PlanSource s) {
  switch (s) {
    case tma_idl::PLAN_SOLVED: return PlanSource::Solved;
    case tma_idl::PLAN_SHIFTED: return PlanSource::Shifted;
    default: return PlanSource::Hold;
  }
}

}  // namespace

std::string check_bounds(const AdvisoryMessage& m) {
  std::string why;
  check_chars(why, "id", m.id, IdlBounds::aircraft_id_chars);
  check_chars(why, "callsign", m.callsign, IdlBounds::callsign_chars);
  check_chars(why, "performance_type", m.performance_type, IdlBounds::icao_type_chars);
  check_items(why, "trajectory", m.trajectory.size(), IdlBounds::trajectory_steps);
  check_chars(why, "landing.runway", m.landing.runway, IdlBounds::runway_chars);
  return why;
}

tma_idl::Advisory to_idl(const AdvisoryMessage& m) {
  tma_idl::Advisory a;
  a.id(m.id);
  a.callsign(m.callsign);
  a.update(m.update);
  a.valid_from_s(m.valid_from_s);
  a.step_s(m.step_s);
  a.plan_source(to_idl_source(m.plan_source));
  if (!m.trajectory.empty()) a.next(to_idl_control(m.trajectory.front().control, m.trajectory.front().thrust_n));
  a.terms().heading_deg(m.terms.heading_deg);
  a.terms().altitude_ft(m.terms.altitude_ft);
  a.terms().speed_kt(m.terms.speed_kt);
  a.terms().vertical_rate_fpm(m.terms.vertical_rate_fpm);
  a.trajectory().reserve(m.trajectory.size());
  for (const PlanStepMessage& s : m.trajectory) {
    tma_idl::PlanStep p;
    p.time_s(s.time_s);
    p.control(to_idl_control(s.control, s.thrust_n));
    p.x_m(s.state.x_m);
    p.y_m(s.state.y_m);
    p.z_m(s.state.z_m);
    p.tas_mps(s.state.tas_mps);
    p.heading_deg(chi_to_compass_deg(s.state.chi_rad));
    p.mass_kg(s.state.mass_kg);
    a.trajectory().push_back(p);
  }
  a.costs().total(unit_interval(m.costs.total));
  a.costs().bearing(unit_interval(m.costs.bearing));
  a.costs().fuel(unit_interval(m.costs.fuel));
  a.costs().altitude(unit_interval(m.costs.altitude));
  a.costs().speed(unit_interval(m.costs.speed));
  a.costs().heading(unit_interval(m.costs.heading));
  a.costs().descent(unit_interval(m.costs.descent));
  a.flags().predicted_conflict(m.flags.predicted_conflict);
  a.flags().no_feasible_plan(m.flags.no_feasible_plan);
  a.flags().fallback(m.flags.fallback);
  a.flags().input_rejected(m.flags.input_rejected);
  a.flags().surrogate_type(m.flags.surrogate_type);
  a.flags().stopped_early(m.flags.stopped_early);
  a.flags().coasted(m.flags.coasted);
  a.iterations(static_cast<std::uint16_t>(std::clamp(m.iterations, 0, 65535)));
  a.performance_type(m.performance_type);
  a.landing().number(static_cast<std::uint16_t>(std::clamp(m.landing.number, 0, 65535)));
  a.landing().runway(m.landing.runway);
  a.landing().threshold_time_s(m.landing.threshold_time_s);
  a.landing().delay_s(m.landing.delay_s);
  a.landing().wake_category(m.landing.wake_category);
  a.landing().priority(to_idl_priority(m.landing.priority));
  return a;
}

AdvisoryMessage from_idl(const tma_idl::Advisory& a) {
  AdvisoryMessage m;
  m.id = a.id().to_string();
  m.callsign = a.callsign().to_string();
  m.update = a.update();
  m.valid_from_s = a.valid_from_s();
  m.step_s = a.step_s();
  m.plan_source = from_idl_source(a.plan_source());
  m.terms.heading_deg = a.terms().heading_deg();
  m.terms.altitude_ft = a.terms().altitude_ft();
  m.terms.speed_kt = a.terms().speed_kt();
  m.terms.vertical_rate_fpm = a.terms().vertical_rate_fpm();
  for (const tma_idl::PlanStep& p : a.trajectory()) {
    PlanStepMessage s;
    s.time_s = p.time_s();
    s.control = from_idl_control(p.control());
    s.thrust_n = p.control().thrust_n();
    s.state.x_m = to_real(p.x_m());
    s.state.y_m = to_real(p.y_m());
    s.state.z_m = to_real(p.z_m());
    s.state.tas_mps = to_real(p.tas_mps());
    s.state.chi_rad = compass_deg_to_chi(p.heading_deg());
    s.state.mass_kg = to_real(p.mass_kg());
    m.trajectory.push_back(s);
  }
  m.costs.total = to_real(a.costs().total());
  m.costs.bearing = to_real(a.costs().bearing());
  m.costs.fuel = to_real(a.costs().fuel());
  m.costs.altitude = to_real(a.costs().altitude());
  m.costs.speed = to_real(a.costs().speed());
  m.costs.heading = to_real(a.costs().heading());
  m.costs.descent = to_real(a.costs().descent());
  m.flags.predicted_conflict = a.flags().predicted_conflict();
  m.flags.no_feasible_plan = a.flags().no_feasible_plan();
  m.flags.fallback = a.flags().fallback();
  m.flags.input_rejected = a.flags().input_rejected();
  m.flags.surrogate_type = a.flags().surrogate_type();
  m.flags.stopped_early = a.flags().stopped_early();
  m.flags.coasted = a.flags().coasted();
  m.iterations = a.iterations();
  m.performance_type = a.performance_type().to_string();
  m.landing.number = a.landing().number();
  m.landing.runway = a.landing().runway().to_string();
  m.landing.threshold_time_s = a.landing().threshold_time_s();
  m.landing.delay_s = a.landing().delay_s();
  m.landing.wake_category = a.landing().wake_category();
  m.landing.priority = from_idl_priority(a.landing().priority());
  return m;
}

} // namespace tma::dds
