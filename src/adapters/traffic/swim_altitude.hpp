#pragma once
/// @file swim_altitude.hpp
/// @brief FAA SWIM `simpleAltitude` strings: hundreds of feet with an optional flag,
/// "260" (assigned or reported), "260C" (beacon reported, within conformance), "260T"
/// (interim), "" (missing). Allowed form: [0-9]{0,3}[CT]?
#include <string_view>

namespace tma::traffic {

enum class SwimAltitudeStatus { Ok, Missing, BadNumber, UnknownSuffix };

struct SwimAltitude {
  SwimAltitudeStatus status = SwimAltitudeStatus::Missing;
  double altitude_ft = 0;  ///< valid when status is Ok
  char flag = '\0';        ///< 'C', 'T' or '\0'
};

/// All three forms are read as the aircraft's altitude: in the SFO day the plain form follows
/// climbs and descents sample by sample like the C form, so it is not only a clearance.
SwimAltitude parse_swim_altitude(std::string_view text);

} // namespace tma::traffic
