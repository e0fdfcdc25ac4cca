#include "utc_span.hpp"

#include "adapters/traffic/utc_time.hpp"

namespace tma::study {

std::string clock_span(double from_s, double to_s) {
  return traffic::format_iso8601_utc(from_s).substr(11, 5) + "-" + traffic::format_iso8601_utc(to_s).substr(11, 5);
}

std::string span_text(double from_s, double to_s) {
  const std::string a = traffic::format_iso8601_utc(from_s), b = traffic::format_iso8601_utc(to_s);
  return a.substr(0, 10) + " " + a.substr(11, 5) + " to " + b.substr(0, 10) + " " + b.substr(11, 5) + " UTC";
}

} // namespace tma::study
