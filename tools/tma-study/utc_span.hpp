#pragma once
/// @file utc_span.hpp
/// @brief A window's UTC span as the study's tables and titles print it.
#include <string>

namespace tma::study {

/// "14:50-15:20": the clock times, for rows whose date is the study's.
std::string clock_span(double from_s, double to_s);

/// "2020-03-02 09:00 to 2020-03-03 09:00 UTC".
std::string span_text(double from_s, double to_s);

} // namespace tma::study
