#include "refly_scenario.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "adapters/traffic/core_conversion.hpp"
#include "adapters/traffic/track_interpolation.hpp"
#include "core/angles.hpp"
#include "core/entry_states.hpp"
#include "core/runway_frame.hpp"

namespace tma::refly {
namespace {

/// A departure whose track starts inside the TMA below this height took off in the data
/// (SWIM tracks start about 300 m up); one starting higher is a track that began in the air.
constexpr double kTakeOffTrackStartMaxM = 1500.0;

traffic::TrackPoint point_at(const traffic::Track& t, double time_s) {
  const std::vector<traffic::TrackPoint>& p = t.points;
  if (time_s <= p.front().time_s) return p.front();
  for (std::size_t k = 0; k + 1 < p.size(); ++k) {
    if (time_s <= p[k + 1].time_s) {
      return p[k + 1].time_s > p[k].time_s ? traffic::interpolate_at(p[k], p[k + 1], time_s) : p[k + 1];
    }
  }
  return p.back();
}

bool finite_state(const AircraftState& s) {
  return std::isfinite(s.x_m) && std::isfinite(s.y_m) && std::isfinite(s.z_m) && std::isfinite(s.tas_mps) &&
         std::isfinite(s.chi_rad) && std::isfinite(s.mass_kg);
}

} // namespace

const char* to_string(StartKind kind) {
  switch (kind) {
    case StartKind::TmaEntry: return "TMA entry";
    case StartKind::WindowStart: return "window start";
    case StartKind::Runway: return "runway";
  }
  return "?";
}

std::vector<const traffic::TmaPassage*> passages_in_window(const std::vector<traffic::TmaPassage>& passages,
                                                           double from_s, double to_s) {
  const traffic::TimeWindow w{from_s, to_s};
  std::vector<const traffic::TmaPassage*> out;
  for (const traffic::TmaPassage& p : passages) {
    if (traffic::in_window(p, w, traffic::WindowSelect::Active)) out.push_back(&p);
  }
  return out;
}

traffic::Track cut_track(const traffic::Track& track, double from_s, double to_s) {
  traffic::Track out = track;
  out.points.clear();
  if (track.points.empty() || to_s < from_s) return out;
  if (from_s > track.points.back().time_s || to_s < track.points.front().time_s) return out;
  out.points.push_back(point_at(track, from_s));
  for (const traffic::TrackPoint& p : track.points) {
    if (p.time_s > from_s && p.time_s < to_s) out.points.push_back(p);
  }
  if (to_s > from_s) out.points.push_back(point_at(track, std::min(to_s, track.points.back().time_s)));
  if (out.points.size() == 2 && out.points[1].time_s <= out.points[0].time_s) out.points.pop_back();
  return out;
}

std::optional<double> first_time_within(const traffic::Track& track, double x_m, double y_m, double radius_m) {
  const std::vector<traffic::TrackPoint>& p = track.points;
  auto dist = [&](const traffic::TrackPoint& q) { return std::hypot(q.x_m - x_m, q.y_m - y_m); };
  for (std::size_t k = 0; k < p.size(); ++k) {
    const double d = dist(p[k]);
    if (!(d <= radius_m)) continue;
    if (k == 0) return p[0].time_s;
    // Bisect the straight segment from the point outside to the one inside.
    double lo = 0, hi = 1;
    for (int i = 0; i < 40; ++i) {
      const double mid = 0.5 * (lo + hi);
      if (dist(traffic::interpolate(p[k - 1], p[k], mid)) <= radius_m) hi = mid; else lo = mid;
    }
    return p[k - 1].time_s + hi * (p[k].time_s - p[k - 1].time_s);
  }
  return std::nullopt;
}

std::optional<double> first_time_on_final(const traffic::Track& track, const Runway& runway, double radius_m,
                                          double cone_rad) {
  const RunwayFrame f = runway.frame();
  const std::vector<traffic::TrackPoint>& p = track.points;
  auto dist = [&](const traffic::TrackPoint& q) {
    return std::hypot(q.x_m - runway.threshold_x_m, q.y_m - runway.threshold_y_m);
  };
  for (std::size_t k = 0; k < p.size(); ++k) {
    const traffic::TrackPoint& q = p[k];
    const double course = traffic::is_known(q.track_chi_rad) ? q.track_chi_rad : q.heading_chi_rad;
    if (!traffic::is_known(q.x_m) || !traffic::is_known(course) || !(dist(q) <= radius_m)) continue;
    const RunwayPoint w = to_runway_frame(f, static_cast<real>(q.x_m), static_cast<real>(q.y_m));
    if (!(w.x_m > 0) || std::fabs(std::atan2(w.y_m, w.x_m)) > cone_rad) continue;
    if (std::fabs(wrap_pi(to_runway_heading(f, static_cast<real>(course)) - kPi)) > 30.0 * kDegToRad) continue;
    if (k == 0 || dist(p[k - 1]) <= radius_m) return q.time_s;
    traffic::Track seg;
    seg.points = {p[k - 1], q};
    return first_time_within(seg, runway.threshold_x_m, runway.threshold_y_m, radius_m);
  }
  return std::nullopt;
}

ReflyScenario build_refly_scenario(const std::vector<traffic::TmaPassage>& passages, const Airport& airport,
                                   performance::PerformanceCatalog& catalog, const ModelSettings& model,
                                   const ReflySettings& s) {
  if (!(s.to_s > s.from_s)) throw std::invalid_argument("refly: the window's end must be after its start");
  ReflyScenario r;
  r.dt_s = model.dt_s;
  r.from_s = s.from_s;
  r.to_s = s.to_s;
  r.window_steps = static_cast<int>(std::ceil((s.to_s - s.from_s) / r.dt_s));
  const std::vector<const traffic::TmaPassage*> active = passages_in_window(passages, s.from_s, s.to_s);
  r.passages_in_window = active.size();

  // Runways in use: asked, else the window's own use, else the airport file's.
  r.runway_use = count_runway_use(airport, active, s.runway_match);
  r.airport = airport;
  r.airport.arrival_runway =
      choose_runway(s.arrival_runway, r.runway_use.arrivals, airport.arrival_runway, r.arrival_runway_why);
  r.airport.departure_runway =
      choose_runway(s.departure_runway, r.runway_use.departures, airport.departure_runway, r.departure_runway_why);
  const Runway& arrival_rwy = r.airport.runway(r.airport.arrival_runway);  // throws naming an unknown runway
  const Runway& departure_rwy = r.airport.runway(r.airport.departure_runway);

  r.scenario.name = "refly " + airport.name;
  r.scenario.max_steps = r.window_steps + s.grace_steps;
  for (const traffic::TmaPassage* p : active) {
    const traffic::Track& t = p->track;
    const std::optional<Role> role = traffic::to_core_role(t.role);
    if (!role) {
      r.skipped.push_back({t.flight_id, t.icao_type, "neither arrival nor departure (the model flies only those)"});
      continue;
    }
    if (t.points.empty()) {
      r.skipped.push_back({t.flight_id, t.icao_type, "no track points"});
      continue;
    }
    const performance::TypeResolution type = catalog.resolve(t.icao_type);
    const PerformanceParams& perf = catalog.table().at(static_cast<std::size_t>(type.index));
    ReflyFlight f;
    f.flight_id = t.flight_id;
    f.icao_type = t.icao_type;
    f.model_type = type.model_type;
    f.surrogate = type.surrogate;
    f.model = type.surrogate ? "surrogate " + type.model_type + ": " + type.reason : type.model;
    f.role = *role;
    f.mass_kg = *role == Role::Departure ? perf.mtow_kg : arrival_mass_kg(perf);
    f.recorded_runway =
        *role == Role::Arrival
            ? (p->ends_inside ? runway_end_of(airport, t.points.back(), true, s.runway_match) : std::string())
            : (p->starts_inside ? runway_end_of(airport, t.points.front(), false, s.runway_match) : std::string());

    ScenarioAircraft a;
    a.id = t.flight_id;
    a.type = t.icao_type.empty() ? type.model_type : t.icao_type;
    a.role = *role;
    a.perf_index = type.index;
    const bool took_off = *role == Role::Departure && p->starts_inside && p->entry_time_s >= s.from_s &&
                          traffic::is_known(p->entry.z_m) && p->entry.z_m < kTakeOffTrackStartMaxM;
    if (took_off) {
      f.start = StartKind::Runway;
      f.start_time_s = p->entry_time_s;
      a.initial = departure_entry_state(r.airport, perf);
    } else if (p->entry_time_s >= s.from_s) {
      f.start = StartKind::TmaEntry;
      f.start_time_s = p->entry_time_s;
      a.initial = traffic::to_aircraft_state(p->entry, f.mass_kg);
    } else {
      f.start = StartKind::WindowStart;
      f.start_time_s = s.from_s;
      a.initial = traffic::to_aircraft_state(point_at(t, s.from_s), f.mass_kg);
    }
    a.initial.mass_kg = static_cast<real>(f.mass_kg);
    if (!finite_state(a.initial)) {
      r.skipped.push_back({t.flight_id, t.icao_type, "no complete recorded state (position, height, speed, heading) "
                                                     "at its start"});
      continue;
    }
    a.initial.z_m = std::max(a.initial.z_m, 0.0f);
    a.entry_step = static_cast<int>(std::lround((f.start_time_s - s.from_s) / r.dt_s));
    if (*role == Role::Departure) {
      a.desired_bearing_rad = p->ends_inside ? departure_rwy.landing_chi_rad
                                             : static_cast<real>(std::atan2(p->exit.y_m, p->exit.x_m));
      if (s.departure_targets_from_data && !p->ends_inside) {
        // Within the scenario file's ranges and the envelope (a target above v_max is moot).
        if (traffic::is_known(p->exit.z_m)) {
          a.target_alt_m = static_cast<real>(std::clamp(p->exit.z_m, 500.0, 15000.0));
        }
        const AircraftState x = traffic::to_aircraft_state(p->exit, f.mass_kg);
        if (std::isfinite(x.tas_mps)) {
          a.target_tas_mps = std::clamp(x.tas_mps, std::max(60.0f, model.envelope.tas_min_mps),
                                        std::min(300.0f, model.envelope.tas_max_mps));
        }
      }
    }

    double end_s = p->exit_time_s;
    if (*role == Role::Arrival && p->ends_inside && s.recorded_to_gate) {
      const traffic::Track from_start = cut_track(t, f.start_time_s, p->exit_time_s);
      if (const auto gate =
              first_time_on_final(from_start, arrival_rwy, model.landing.radius_m, 2.0 * model.landing.cone_rad)) {
        end_s = std::max(*gate, f.start_time_s);
      }
    }
    f.recorded = cut_track(t, f.start_time_s, end_s);
    f.recorded_duration_s = end_s - f.start_time_s;
    r.scenario.aircraft.push_back(a);
    r.flights.push_back(std::move(f));
  }
  return r;
}

} // namespace tma::refly
