#pragma once
/// @file update_line.hpp
/// @brief The one line tma-advisord prints per update.
#include <string>

#include "adapters/dds/messages.hpp"

namespace tma::advisord {

/// e.g. "update   12  active  5  solve  123.4 ms (budget 300.0)  iter 16  deadline met
/// conflicts 0  fallbacks 0  rejected 0"
std::string update_line(const dds::StatusMessage& s);

} // namespace tma::advisord
