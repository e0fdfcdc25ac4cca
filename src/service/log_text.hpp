#pragma once
/// @file log_text.hpp
/// @brief Text from the wire made safe for a log line (issue 22): ids, callsigns and types
/// come from any source, and an escape sequence or a newline in one must not reach a
/// terminal or forge a log line. Printable ASCII is kept; every other byte is written \xNN,
/// and a backslash as \\, so the escaped text reads back unambiguously.
#include <string>

namespace tma::service {

std::string log_text(const std::string& raw);

}  // namespace tma::service
