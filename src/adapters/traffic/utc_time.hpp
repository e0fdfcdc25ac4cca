#pragma once
/// @file utc_time.hpp
/// @brief ISO 8601 UTC timestamps to and from seconds since 1970 (no time zone database:
/// every source here is in UTC).
#include <optional>
#include <string>
#include <string_view>

namespace tma::traffic {

/// Parses "YYYY-MM-DDTHH:MM:SS[.fff][Z|+00:00]" (a space may replace the 'T'). Returns
/// nothing for any other form, for out-of-range fields, and for non-zero UTC offsets.
std::optional<double> parse_iso8601_utc(std::string_view text);

/// A time-window bound as a user types it: ISO 8601 UTC, or seconds since 1970.
std::optional<double> parse_time_bound(const std::string& text);

/// Whether a time can be a recording's: from 1970 up to 2100 (a larger number is a unit
/// mistake, e.g. milliseconds read as seconds, or garbage).
bool is_plausible_utc(double time_s);

/// "YYYY-MM-DDTHH:MM:SSZ", rounded down to the second; "(invalid time)" for NaN or a time
/// beyond a million years.
std::string format_iso8601_utc(double time_s);

} // namespace tma::traffic
