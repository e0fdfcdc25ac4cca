#include "display_json.hpp"

#include <cmath>

#include "core/angles.hpp"
#include "core/constants.hpp"

namespace tma::display {

namespace {

constexpr double kMToFt = 1.0 / kFtToM;
constexpr double kMpsToKt = 1.0 / kKtToMps;
constexpr double kMpsToFpm = 60.0 / kFtToM;

/// Metres rounded to 0.1 m: the page needs no more, and frames stay small.
double m1(double v) { return std::round(v * 10.0) / 10.0; }

nlohmann::json point(double x_m, double y_m) { return nlohmann::json::array({m1(x_m), m1(y_m)}); }

nlohmann::json runway_point(const RunwayFrame& f, double xr_m, double yr_m) {
  return point(f.threshold_x_m + xr_m * f.cos_axis - yr_m * f.sin_axis,
               f.threshold_y_m + xr_m * f.sin_axis + yr_m * f.cos_axis);
}

nlohmann::json envelope_outline(const Runway& r, const LandingEnvelope& e) {
  const RunwayFrame f = r.frame();
  nlohmann::json w = nlohmann::json::array({runway_point(f, 0, 0)});
  constexpr int kArcPoints = 24;
  for (int k = 0; k <= kArcPoints; ++k) {
    const double a = -e.cone_rad + 2.0 * e.cone_rad * k / kArcPoints;
    w.push_back(runway_point(f, e.radius_m * std::cos(a), e.radius_m * std::sin(a)));
  }
  return w;
}

const char* role_name(Role r) { return r == Role::Arrival ? "arrival" : "departure"; }

nlohmann::json flags_json(const AdviceFlags& f) {
  return {{"fallback", f.fallback},           {"surrogate_type", f.surrogate_type}, {"no_feasible_plan", f.no_feasible_plan},
          {"input_rejected", f.input_rejected}, {"predicted_conflict", f.predicted_conflict}, {"coasted", f.coasted}};
}

nlohmann::json costs_json(const CostBreakdown& c) {
  return {{"bearing", c.bearing},   {"fuel", c.fuel},         {"altitude", c.altitude},
          {"speed", c.speed},       {"heading", c.heading},   {"descent", c.descent},
          {"progress", c.progress}, {"smoothness", c.smoothness}, {"total", c.total}};
}

nlohmann::json plan_json(const std::vector<PlanStep>& plan) {
  nlohmann::json steps = nlohmann::json::array();
  for (const PlanStep& p : plan) {
    steps.push_back({{"t_s", p.time_s},
                     {"x_m", m1(p.state.x_m)},
                     {"y_m", m1(p.state.y_m)},
                     {"alt_ft", std::round(p.state.z_m * kMToFt)},
                     {"tas_kt", std::round(p.state.tas_mps * kMpsToKt)},
                     {"hdg_deg", std::round(chi_to_compass_deg(p.state.chi_rad))},
                     {"throttle", std::round(engine_throttle(p.control) * 1000.0) / 1000.0},
                     {"speed_brake", std::round(speed_brake_deployed(p.control) * 100.0) / 100.0},
                     {"bank_deg", std::round(p.control.bank_rad * kRadToDeg * 10.0) / 10.0},
                     {"climb_deg", std::round(p.control.climb_rad * kRadToDeg * 100.0) / 100.0}});
  }
  return steps;
}

nlohmann::json advice_json(const Advice& a) {
  nlohmann::json o = {{"update", a.update},
          {"hdg_deg", std::round(a.heading_deg)},
          {"alt_ft", std::round(a.altitude_ft)},
          {"speed_kt", std::round(a.speed_kt)},
          {"vs_fpm", std::round(a.vertical_rate_fpm)},
          {"flags", flags_json(a.flags)},
          {"plan_source", a.plan_source},
          {"performance_type", a.performance_type},
          {"iterations", a.iterations},
          {"costs", costs_json(a.costs)},
          {"plan", plan_json(a.plan)}};
  if (a.landing.number > 0) {
    o["landing"] = {{"number", a.landing.number},
                    {"runway", a.landing.runway},
                    {"delay_s", std::round(a.landing.delay_s)},
                    {"wake", std::string(1, a.landing.wake_category)},
                    {"priority", a.landing.priority}};
  }
  return o;
}

nlohmann::json aircraft_json(const DisplayAircraft& a) {
  nlohmann::json predicted = nlohmann::json::array();
  for (const PredictedPoint& p : a.predicted) predicted.push_back(point(p.x_m, p.y_m));
  nlohmann::json o = {{"id", a.id},
                      {"callsign", a.callsign.empty() ? a.id : a.callsign},
                      {"type", a.type},
                      {"role", role_name(a.role)},
                      {"x_m", m1(a.state.x_m)},
                      {"y_m", m1(a.state.y_m)},
                      {"alt_ft", std::round(a.state.z_m * kMToFt)},
                      {"gs_kt", std::round(a.ground_speed_mps * kMpsToKt)},
                      {"hdg_deg", std::round(chi_to_compass_deg(a.state.chi_rad))},
                      {"vs_fpm", std::round(a.vertical_rate_mps * kMpsToFpm / 10.0) * 10.0},
                      {"infeasible_plan", a.infeasible_plan},
                      {"predicted", predicted},
                      {"dead_reckoned", a.dead_reckoned}};
  o["advice"] = a.advice ? advice_json(*a.advice) : nlohmann::json(nullptr);
  return o;
}

nlohmann::json status_json(const DisplayStatus& s) {
  nlohmann::json rejected = nlohmann::json::object();
  for (const RejectedCount& r : s.rejected) rejected[r.reason] = r.count;
  const bool timed = s.solve_ms >= 0;  // a played-back run has no per-update solve times
  auto if_timed = [timed](nlohmann::json v) { return timed ? v : nlohmann::json(nullptr); };
  return {{"update", s.update},
          {"solve_ms", if_timed(std::round(s.solve_ms * 10.0) / 10.0)},
          {"budget_ms", if_timed(std::round(s.budget_ms * 10.0) / 10.0)},
          {"deadline_met", if_timed(s.deadline_met)},
          {"updates_seen", s.updates_seen},
          {"deadlines_met", if_timed(s.deadlines_met)},
          {"fallbacks", s.fallback_advisories},
          {"infeasible", s.infeasible_aircraft},
          {"predicted_conflicts", s.predicted_conflicts},
          {"aircraft", s.active_aircraft},
          {"backend", s.backend},
          {"rejected", rejected}};
}

}  // namespace

nlohmann::json scene_json(const Airport& airport, const ModelSettings& model, const SceneInfo& info) {
  nlohmann::json runways = nlohmann::json::array();
  for (const Runway& r : airport.runways) {
    runways.push_back({{"name", r.name},
                       {"threshold", point(r.threshold_x_m, r.threshold_y_m)},
                       {"end", point(r.threshold_x_m + r.length_m * std::cos(r.landing_chi_rad),
                                     r.threshold_y_m + r.length_m * std::sin(r.landing_chi_rad))},
                       {"arrival", r.name == airport.arrival_runway},
                       {"departure", r.name == airport.departure_runway}});
  }
  nlohmann::json s = {{"type", "scene"},
                      {"title", info.title},
                      {"source", info.source},
                      {"interval_s", info.interval_s},
                      {"rate", info.rate},
                      {"airport", airport.name},
                      {"tma_radius_m", airport.tma_radius_m},
                      {"runways", runways},
                      {"separation", {{"lateral_m", model.separation.horizontal_m},
                                      {"vertical_ft", std::round(model.separation.vertical_m * kMToFt)}}}};
  const Runway& arrival = airport.runway(airport.arrival_runway);
  s["envelope"] = envelope_outline(arrival, model.landing);
  if (model.flow.kind == FlowKind::Intercept) {
    s["join_point"] = runway_point(arrival.frame(), model.flow.join_distance_m, 0);
  } else {
    s["join_point"] = nullptr;  // the report's circles meet the axis only at the threshold
  }
  return s;
}

nlohmann::json frame_json(const DisplayFrame& frame) {
  nlohmann::json aircraft = nlohmann::json::array();
  for (const DisplayAircraft& a : frame.aircraft) aircraft.push_back(aircraft_json(a));
  nlohmann::json conflicts = nlohmann::json::array();
  for (const ConflictPair& c : frame.conflicts) {
    conflicts.push_back({{"a", c.a}, {"b", c.b}, {"t_s", c.time_s}, {"lateral_m", m1(c.lateral_m)},
                         {"vertical_ft", std::round(c.vertical_m * kMToFt)}});
  }
  nlohmann::json f = {{"type", "frame"}, {"update", frame.update}, {"time_s", frame.time_s},
                      {"aircraft", aircraft}, {"conflicts", conflicts}};
  f["status"] = frame.status ? status_json(*frame.status) : nlohmann::json(nullptr);
  return f;
}

} // namespace tma::display
