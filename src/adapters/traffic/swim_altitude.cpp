#include "swim_altitude.hpp"

#include "number_text.hpp"

namespace tma::traffic {

SwimAltitude parse_swim_altitude(std::string_view text) {
  text = trim_blanks(text);
  if (text.empty()) return {};
  SwimAltitude out;
  const char last = text.back();
  if (last < '0' || last > '9') {
    if (last != 'C' && last != 'T') {
      out.status = SwimAltitudeStatus::UnknownSuffix;
      out.flag = last;
      return out;
    }
    out.flag = last;
    text.remove_suffix(1);
  }
  if (text.empty() || text.size() > 3) {
    out.status = SwimAltitudeStatus::BadNumber;
    return out;
  }
  int hundreds = 0;
  for (char c : text) {
    if (c < '0' || c > '9') {
      out.status = SwimAltitudeStatus::BadNumber;
      return out;
    }
    hundreds = hundreds * 10 + (c - '0');
  }
  out.status = SwimAltitudeStatus::Ok;
  out.altitude_ft = 100.0 * hundreds;
  return out;
}

} // namespace tma::traffic
