#include "utc_time.hpp"

#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>

#include "number_text.hpp"

namespace tma::traffic {
namespace {

bool is_leap(std::int64_t year) { return (year % 4 == 0 && year % 100 != 0) || year % 400 == 0; }

// Leap years in [1, year - 1]: the Gregorian rule counted in closed form.
std::int64_t leap_years_before(std::int64_t year) {
  const std::int64_t y = year - 1;
  return y / 4 - y / 100 + y / 400;
}

std::int64_t days_since_1970(std::int64_t year, int month, int day) {
  constexpr std::array<int, 12> kDaysBeforeMonth{0, 31, 59, 90, 120, 151, 181, 212, 243, 273, 304, 334};
  std::int64_t days = 365 * (year - 1970) + leap_years_before(year) - leap_years_before(1970);
  days += kDaysBeforeMonth[static_cast<std::size_t>(month - 1)];
  if (month > 2 && is_leap(year)) ++days;
  return days + day - 1;
}

int days_in_month(std::int64_t year, int month) {
  constexpr std::array<int, 12> kDays{31, 28, 31, 30, 31, 30, 31, 31, 30, 31, 30, 31};
  return month == 2 && is_leap(year) ? 29 : kDays[static_cast<std::size_t>(month - 1)];
}

// Reads exactly `width` digits at `pos`.
std::optional<int> digits(std::string_view text, std::size_t pos, std::size_t width) {
  if (pos + width > text.size()) return std::nullopt;
  int value = 0;
  for (std::size_t i = pos; i < pos + width; ++i) {
    const char c = text[i];
    if (c < '0' || c > '9') return std::nullopt;
    value = value * 10 + (c - '0');
  }
  return value;
}

} // namespace

std::optional<double> parse_iso8601_utc(std::string_view text) {
  text = trim_blanks(text);
  // Fixed layout up to the seconds: YYYY-MM-DDTHH:MM:SS
  if (text.size() < 19 || text[4] != '-' || text[7] != '-' || (text[10] != 'T' && text[10] != ' ') ||
      text[13] != ':' || text[16] != ':') {
    return std::nullopt;
  }
  const auto year = digits(text, 0, 4), month = digits(text, 5, 2), day = digits(text, 8, 2);
  const auto hour = digits(text, 11, 2), minute = digits(text, 14, 2), second = digits(text, 17, 2);
  if (!year || !month || !day || !hour || !minute || !second) return std::nullopt;
  if (*month < 1 || *month > 12 || *day < 1 || *day > days_in_month(*year, *month) || *hour > 23 ||
      *minute > 59 || *second > 60) {
    return std::nullopt;
  }
  std::string_view rest = text.substr(19);
  double fraction = 0;
  if (!rest.empty() && rest.front() == '.') {
    std::size_t n = 1;
    double scale = 0.1;
    while (n < rest.size() && rest[n] >= '0' && rest[n] <= '9') {
      fraction += scale * (rest[n] - '0');
      scale *= 0.1;
      ++n;
    }
    if (n == 1) return std::nullopt;
    rest.remove_prefix(n);
  }
  if (!(rest.empty() || rest == "Z" || rest == "+00:00" || rest == "+0000")) return std::nullopt;
  const std::int64_t days = days_since_1970(*year, *month, *day);
  return static_cast<double>(days * 86400 + *hour * 3600 + *minute * 60 + *second) + fraction;
}

bool is_plausible_utc(double time_s) {
  constexpr double kYear2100 = 4102444800.0;
  return time_s >= 0.0 && time_s < kYear2100;
}

std::string format_iso8601_utc(double time_s) {
  // Beyond +-3e13 s (a million years) the year no longer fits the format; NaN has no date.
  if (!(std::fabs(time_s) < 3e13)) return "(invalid time)";
  const auto total = static_cast<std::int64_t>(std::floor(time_s));
  std::int64_t days = total / 86400;
  std::int64_t secs = total % 86400;
  if (secs < 0) {
    secs += 86400;
    --days;
  }
  // Walk from 1970 by years then months: at most a few hundred steps for any real date.
  std::int64_t year = 1970;
  while (days < 0) {
    --year;
    days += is_leap(year) ? 366 : 365;
  }
  while (days >= (is_leap(year) ? 366 : 365)) {
    days -= is_leap(year) ? 366 : 365;
    ++year;
  }
  int month = 1;
  while (days >= days_in_month(year, month)) {
    days -= days_in_month(year, month);
    ++month;
  }
  std::array<char, 128> buf{};  // room for any 64-bit field, so no truncation
  std::snprintf(buf.data(), buf.size(), "%04lld-%02d-%02lldT%02lld:%02lld:%02lldZ",
                static_cast<long long>(year), month, static_cast<long long>(days + 1),
                static_cast<long long>(secs / 3600), static_cast<long long>(secs % 3600 / 60),
                static_cast<long long>(secs % 60));
  return std::string(buf.data());
}

std::optional<double> parse_time_bound(const std::string& text) {
  if (const auto iso = parse_iso8601_utc(text)) return iso;
  const ParsedNumber n = parse_number(text);
  if (n.status == NumberStatus::Ok) return n.value;
  return std::nullopt;
}

} // namespace tma::traffic
