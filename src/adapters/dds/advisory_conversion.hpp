#pragma once
/// @file advisory_conversion.hpp
/// @brief Advisory sample <-> AdvisoryMessage. The sample's `next` control is the first
/// step of the trajectory; plan controls come back bit for bit.
#include <string>

#include "messages.hpp"
#include "tma_idl/advisory.h"

namespace tma::dds {

/// Empty when the message fits the IDL bounds (strings, trajectory of at most 32 steps),
/// else what does not. A bounded sequence that is too long makes write() fail silently in
/// Fast DDS 2.9 (TOOLCHAIN.md), so writers call this first.
std::string check_bounds(const AdvisoryMessage& m);
/// Precondition: check_bounds(m) is empty.
tma_idl::Advisory to_idl(const AdvisoryMessage& m);
AdvisoryMessage from_idl(const tma_idl::Advisory& a);

} // namespace tma::dds
