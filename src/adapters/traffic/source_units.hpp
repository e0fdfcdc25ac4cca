#pragma once
/// @file source_units.hpp
/// @brief Units a data source may use, and their conversion to SI (ARCHITECTURE decision 8:
/// feet, knots and degrees exist only at the edges).

#include <cmath>

namespace tma::traffic {

constexpr double kFeetToMetres = 0.3048;
constexpr double kKnotsToMps = 1852.0 / 3600.0;
constexpr double kFeetPerMinuteToMps = 0.3048 / 60.0;
constexpr double kKmhToMps = 1000.0 / 3600.0;

enum class AltitudeUnit { Metres, Feet, HundredsOfFeet };
enum class SpeedUnit { MetresPerSecond, Knots, KilometresPerHour };
enum class VerticalRateUnit { MetresPerSecond, FeetPerMinute };
/// How a time field is written: ISO 8601 UTC text, or a number since 1970.
enum class TimeEncoding { Iso8601, EpochSeconds, EpochMilliseconds };

constexpr double to_metres(double value, AltitudeUnit unit) {
  switch (unit) {
    case AltitudeUnit::Feet: return value * kFeetToMetres;
    case AltitudeUnit::HundredsOfFeet: return value * 100.0 * kFeetToMetres;
    case AltitudeUnit::Metres: break;
  }
  return value;
}

constexpr double to_mps(double value, SpeedUnit unit) {
  switch (unit) {
    case SpeedUnit::Knots: return value * kKnotsToMps;
    case SpeedUnit::KilometresPerHour: return value * kKmhToMps;
    case SpeedUnit::MetresPerSecond: break;
  }
  return value;
}

constexpr double to_mps(double value, VerticalRateUnit unit) {
  return unit == VerticalRateUnit::FeetPerMinute ? value * kFeetPerMinuteToMps : value;
}

/// A compass angle in [0, 360) degrees.
inline double wrap_degrees_360(double deg) {
  const double d = std::fmod(deg, 360.0);
  return d < 0 ? d + 360.0 : d;
}

} // namespace tma::traffic
