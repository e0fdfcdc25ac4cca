#include "localise.hpp"

namespace tma::traffic {

void localise(Track& track, const geodesy::LocalFrame& frame) {
  const double h0 = frame.field_elevation_m();
  for (TrackPoint& p : track.points) {
    // x/y do not depend on the height in the model frame, so an unknown altitude is fine.
    const double h = is_known(p.altitude_msl_m) ? p.altitude_msl_m : h0;
    const geodesy::LocalPoint m = frame.to_model({p.lat_deg, p.lon_deg, h});
    p.x_m = m.x_m;
    p.y_m = m.y_m;
    p.z_m = is_known(p.altitude_msl_m) ? m.z_m : kUnknown;
    p.track_chi_rad =
        is_known(p.track_true_deg) ? frame.true_course_to_chi_rad(p.lat_deg, p.lon_deg, p.track_true_deg) : kUnknown;
  }
}

} // namespace tma::traffic
