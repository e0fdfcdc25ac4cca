#include "track_cleaner.hpp"

#include <algorithm>

#include "jump_filter.hpp"
#include "kinematics.hpp"
#include "localise.hpp"
#include "role_inference.hpp"
#include "time_order.hpp"

namespace tma::traffic {

bool clean_track(Track& track, const geodesy::LocalFrame& frame, const CleaningSettings& s, RejectionLog& log) {
  sort_and_drop_duplicates(track, log);
  localise(track, frame);
  reject_implausible_points(track, s, log);
  fill_altitude_gaps(track, frame.field_elevation_m(), log);
  if (track.points.size() < std::max<std::size_t>(s.min_points, 1)) {
    log.add(Reject::TooFewPoints, "flight " + track.flight_id + ": " + std::to_string(track.points.size()) +
                                      " points left after cleaning (" + track.source + ")");
    return false;
  }
  derive_missing_kinematics(track);
  compute_air_data(track, s.wind_u_mps, s.wind_v_mps);
  fill_role_from_shape(track, s.role_near_airport_m, s.role_low_height_m);
  return true;
}

void clean_tracks(std::vector<Track>& tracks, const geodesy::LocalFrame& frame, const CleaningSettings& s,
                  RejectionLog& log) {
  std::vector<Track> kept;
  kept.reserve(tracks.size());
  for (Track& t : tracks) {
    if (clean_track(t, frame, s, log)) kept.push_back(std::move(t));
  }
  tracks = std::move(kept);
}

} // namespace tma::traffic
