#pragma once
/// @file csv_line.hpp
/// @brief Splits one CSV line into fields (RFC 4180 quoting: "a,b" and "" inside quotes).
#include <string>
#include <string_view>
#include <vector>

namespace tma::traffic {

/// Splits `line` at `delimiter` outside double quotes, removing the quotes. Returns false
/// (and leaves `fields` partial) on an unterminated quote. A trailing CR is ignored, so
/// files with Windows line ends read the same.
bool split_csv_line(std::string_view line, char delimiter, std::vector<std::string>& fields);

} // namespace tma::traffic
