#include "role_inference.hpp"

#include <cmath>

namespace tma::traffic {
namespace {

bool near_and_low(const TrackPoint& p, double near_airport_m, double low_height_m) {
  return std::hypot(p.x_m, p.y_m) <= near_airport_m && is_known(p.z_m) && p.z_m <= low_height_m;
}

} // namespace

TrackRole infer_role_from_shape(const Track& track, double near_airport_m, double low_height_m) {
  if (track.points.size() < 2) return TrackRole::Unknown;
  const bool starts_here = near_and_low(track.points.front(), near_airport_m, low_height_m);
  const bool ends_here = near_and_low(track.points.back(), near_airport_m, low_height_m);
  if (ends_here && !starts_here) return TrackRole::Arrival;
  if (starts_here && !ends_here) return TrackRole::Departure;
  return TrackRole::Unknown;
}

void fill_role_from_shape(Track& track, double near_airport_m, double low_height_m) {
  if (track.role != TrackRole::Unknown) return;
  track.role = infer_role_from_shape(track, near_airport_m, low_height_m);
  track.role_source = track.role == TrackRole::Unknown ? RoleSource::None : RoleSource::TrackShape;
}

} // namespace tma::traffic
