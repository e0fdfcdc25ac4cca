#pragma once
/// @file bounds_check.hpp
/// @brief Checks of strings and sequences against IDL bounds, with a message naming the
/// field (the converters' check_bounds functions use them).
#include <cstddef>
#include <string>

namespace tma::dds {

/// Appends to `why` when `value` has more than `max_chars` characters.
inline void check_chars(std::string& why, const char* field, const std::string& value, std::size_t max_chars) {
  if (value.size() <= max_chars) return;
  if (!why.empty()) why += "; ";
  why += std::string(field) + " '" + value + "' has " + std::to_string(value.size()) + " characters, at most " +
         std::to_string(max_chars);
}

/// Appends to `why` when a sequence has more than `max_items` elements.
inline void check_items(std::string& why, const char* field, std::size_t items, std::size_t max_items) {
  if (items <= max_items) return;
  if (!why.empty()) why += "; ";
  why += std::string(field) + " has " + std::to_string(items) + " elements, at most " + std::to_string(max_items);
}

} // namespace tma::dds
