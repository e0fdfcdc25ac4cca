#pragma once
/// @file plausibility.hpp
/// @brief Checks of a sample against what an aircraft in its phase of flight can do (issue
/// 22), beside the absolute ranges of sample_validation.hpp: values inside those ranges but
/// absurd for an aircraft (a height of -400 m next to the runway, 345 m/s at 1,000 m for an
/// A320) are rejected as `implausible`, never advised.
#include <optional>

#include "adapters/dds/messages.hpp"
#include "sample_validation.hpp"

namespace tma::service {

struct PlausibilityLimits {
  /// Lowest height (m, relative to the airport reference point) within floor_radius_m: the
  /// terrain around a runway is not 100 m below it anywhere but in a few mountain valleys.
  double floor_near_m = -100.0;
  double floor_radius_m = 20000.0;
  /// Beyond floor_radius_m the floor falls by this much per metre (terrain may fall away
  /// from a field on a plateau), down to SampleLimits::z_min_m.
  double floor_slope = 0.02;
  /// Fastest true airspeed: the type's cruise Mach plus this, at the speed of sound of the
  /// sample's height (ISA); no airliner flies faster than its MMO, about cruise + 0.08.
  double mach_margin = 0.15;
};

/// The first failed check, or none. `cruise_mach`: the performance type's (0: unknown, no
/// speed check).
std::optional<Rejection> check_plausibility(const dds::StateMessage& m, double cruise_mach,
                                            const PlausibilityLimits& limits);

}  // namespace tma::service
