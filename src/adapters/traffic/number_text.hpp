#pragma once
/// @file number_text.hpp
/// @brief Strict parsing of one number from a text field (CSV cell, JSON string).
#include <string_view>

namespace tma::traffic {

enum class NumberStatus { Ok, Missing, Bad, NonFinite };

struct ParsedNumber {
  NumberStatus status = NumberStatus::Missing;
  double value = 0;
};

/// Parses the whole field as a decimal number (surrounding blanks allowed, a leading '+'
/// allowed). An empty field is Missing; "nan"/"inf" are NonFinite; anything left over after
/// the number ("12a", "1,5") is Bad, so a shifted column is caught rather than truncated.
ParsedNumber parse_number(std::string_view text);

/// Trims blanks (space, tab, CR) from both ends.
std::string_view trim_blanks(std::string_view text);

} // namespace tma::traffic
