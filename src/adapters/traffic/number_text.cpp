#include "number_text.hpp"

#include <charconv>
#include <cmath>

namespace tma::traffic {

std::string_view trim_blanks(std::string_view text) {
  constexpr std::string_view kBlanks = " \t\r\n";
  const std::size_t first = text.find_first_not_of(kBlanks);
  if (first == std::string_view::npos) return {};
  const std::size_t last = text.find_last_not_of(kBlanks);
  return text.substr(first, last - first + 1);
}

ParsedNumber parse_number(std::string_view text) {
  text = trim_blanks(text);
  if (text.empty()) return {NumberStatus::Missing, 0};
  // std::from_chars rejects a leading '+', which some exporters write.
  if (text.front() == '+') text.remove_prefix(1);
  double value = 0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (ec != std::errc() || end != text.data() + text.size()) return {NumberStatus::Bad, 0};
  if (!std::isfinite(value)) return {NumberStatus::NonFinite, value};
  return {NumberStatus::Ok, value};
}

} // namespace tma::traffic
