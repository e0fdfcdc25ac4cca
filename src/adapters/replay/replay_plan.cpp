#include "replay_plan.hpp"

#include <cmath>
#include <algorithm>
#include <limits>
#include <optional>
#include <set>

#include "adapters/traffic/core_conversion.hpp"
#include "adapters/traffic/resample.hpp"
#include "replay_ids.hpp"

namespace tma::replay {
namespace {

bool in_window(double time_s, const traffic::TimeWindow& w) {
  return (!w.from_s || time_s >= *w.from_s) && (!w.to_s || time_s < *w.to_s);
}

bool finite_state(const AircraftState& s) {
  return std::isfinite(s.x_m) && std::isfinite(s.y_m) && std::isfinite(s.z_m) && std::isfinite(s.tas_mps) &&
         std::isfinite(s.chi_rad) && std::isfinite(s.mass_kg);
}

ReplaySample sample_of(const traffic::TrackPoint& p, double mass_kg) {
  ReplaySample s;
  s.time_s = p.time_s;
  s.state = traffic::to_aircraft_state(p, mass_kg);
  s.lat_deg = p.lat_deg;
  s.lon_deg = p.lon_deg;
  s.altitude_msl_m = p.altitude_msl_m;
  s.vertical_rate_mps = traffic::is_known(p.vertical_rate_mps) ? p.vertical_rate_mps : 0.0;
  s.interpolated = (p.derived & traffic::kInterpolated) != 0;
  return s;
}

} // namespace

std::vector<traffic::TrackPoint> replay_points(const traffic::TmaPassage& passage, const ReplaySettings& settings) {
  if (settings.sampling == ReplaySampling::Recorded) return passage.track.points;
  traffic::ResampleSettings rs;
  rs.interval_s = settings.interval_s;
  rs.max_gap_s = settings.max_gap_s;
  return traffic::resample(passage.track, rs).points;
}

ReplayPlan plan_replay(const std::vector<traffic::TmaPassage>& passages, const ReplaySettings& settings,
                       const MassOf& mass_of) {
  ReplayPlan plan;
  std::set<std::string> taken;
  constexpr double kEnd = std::numeric_limits<double>::infinity();
  for (const traffic::TmaPassage& p : passages) {
    if (!traffic::in_window(p, settings.window, traffic::WindowSelect::Active)) continue;
    ++plan.counts.passages_in_window;
    const std::optional<Role> role = traffic::to_core_role(p.track.role);
    if (!role) {
      ++plan.counts.unknown_role;
      continue;
    }
    ReplayFlight f;
    f.flight_id = p.track.flight_id;
    f.callsign = p.track.callsign.substr(0, settings.callsign_chars);
    plan.counts.cut_callsigns += f.callsign.size() < p.track.callsign.size();
    f.icao_type = p.track.icao_type;
    f.role = *role;
    f.entry_time_s = p.entry_time_s;
    f.exit_time_s = p.exit_time_s;
    if (*role == Role::Departure && !p.ends_inside) f.exit_bearing_chi_rad = std::atan2(p.exit.y_m, p.exit.x_m);
    const double mass_kg = mass_of(f.icao_type, f.role);
    for (const traffic::TrackPoint& pt : replay_points(p, settings)) {
      if (!in_window(pt.time_s, settings.window)) continue;
      ReplaySample s = sample_of(pt, mass_kg);
      if (!finite_state(s.state)) {
        ++plan.counts.incomplete_samples;
        continue;
      }
      f.samples.push_back(s);
    }
    if (f.samples.empty()) {
      ++plan.counts.no_samples;
      continue;
    }
    const double last_s = f.samples.back().time_s;
    const double gone_s =
        settings.sampling == ReplaySampling::Interval ? last_s + settings.interval_s : std::max(last_s, f.exit_time_s);
    f.gone_at_s = std::min(gone_s, settings.window.to_s.value_or(kEnd));
    f.id = feed_id(f.flight_id, settings.id_chars, taken);
    plan.counts.shortened_ids += f.id != f.flight_id;
    plan.counts.samples += f.samples.size();
    plan.flights.push_back(std::move(f));
  }
  return plan;
}

} // namespace tma::replay
