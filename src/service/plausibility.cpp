#include "plausibility.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace tma::service {

namespace {

/// ISA speed of sound at height z (troposphere lapse, constant above 11 km).
double speed_of_sound_mps(double z_m) {
  const double t_k = 288.15 - 0.0065 * std::clamp(z_m, 0.0, 11000.0);
  return std::sqrt(1.4 * 287.05 * t_k);
}

}  // namespace

std::optional<Rejection> check_plausibility(const dds::StateMessage& m, double cruise_mach,
                                            const PlausibilityLimits& l) {
  const double d_m = std::hypot(static_cast<double>(m.state.x_m), static_cast<double>(m.state.y_m));
  const double floor_m = l.floor_near_m - l.floor_slope * std::max(0.0, d_m - l.floor_radius_m);
  if (m.state.z_m < floor_m) {
    std::ostringstream s;
    s << "height " << m.state.z_m << " m below the lowest plausible " << floor_m << " m at " << d_m / 1000.0
      << " km from the airport";
    return Rejection{RejectReason::Implausible, s.str()};
  }
  if (cruise_mach > 0.0) {
    const double max_tas = (cruise_mach + l.mach_margin) * speed_of_sound_mps(m.state.z_m);
    if (m.state.tas_mps > max_tas) {
      std::ostringstream s;
      s << "tas_mps " << m.state.tas_mps << " above the type's plausible " << max_tas << " at " << m.state.z_m << " m";
      return Rejection{RejectReason::Implausible, s.str()};
    }
  }
  return std::nullopt;
}

}  // namespace tma::service
