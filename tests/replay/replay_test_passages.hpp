#pragma once
/// @file replay_test_passages.hpp
/// @brief Synthetic TMA passages for the replay's unit tests: level, eastbound at 100 m/s
/// along y = 0, one recorded point every `dt_s`, every value known.
#include <string>

#include "adapters/traffic/tma_clip.hpp"

namespace tma::replay::test {

/// 2020-03-02T17:00:00Z, the start of the SFO day's busiest hour.
constexpr double kT0 = 1583168400.0;

inline traffic::TmaPassage passage(const std::string& id, traffic::TrackRole role, double from_s, double to_s,
                                   double dt_s = 60.0) {
  traffic::TmaPassage p;
  p.track.flight_id = id;
  p.track.callsign = "CS" + id;
  p.track.icao_type = "A320";
  p.track.role = role;
  for (double t = from_s; t <= to_s + 1e-9; t += dt_s) {
    traffic::TrackPoint pt;
    pt.time_s = t;
    pt.x_m = -40000.0 + 100.0 * (t - from_s);
    pt.y_m = 0.0;
    pt.z_m = 3000.0;
    pt.lat_deg = 37.6;
    pt.lon_deg = -122.4 + 1e-5 * (t - from_s);
    pt.altitude_msl_m = 3004.0;
    pt.tas_mps = 100.0;
    pt.ground_speed_mps = 100.0;
    pt.heading_chi_rad = 0.0;
    pt.track_chi_rad = 0.0;
    pt.vertical_rate_mps = 0.0;
    p.track.points.push_back(pt);
  }
  p.entry = p.track.points.front();
  p.exit = p.track.points.back();
  p.entry_time_s = p.entry.time_s;
  p.exit_time_s = p.exit.time_s;
  return p;
}

}  // namespace tma::replay::test
