#pragma once
/// @file status_conversion.hpp
/// @brief ServiceStatus sample <-> StatusMessage.
#include <string>

#include "messages.hpp"
#include "tma_idl/service_status.h"

namespace tma::dds {

/// Empty when the message fits the IDL bounds, else what does not.
std::string check_bounds(const StatusMessage& m);
/// Precondition: check_bounds(m) is empty. Counts beyond the IDL's 16-bit fields saturate.
tma_idl::ServiceStatus to_idl(const StatusMessage& m);
StatusMessage from_idl(const tma_idl::ServiceStatus& s);

} // namespace tma::dds
