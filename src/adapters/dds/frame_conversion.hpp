#pragma once
/// @file frame_conversion.hpp
/// @brief SurveillanceFrame sample <-> FrameMessage.
#include <string>

#include "messages.hpp"
#include "tma_idl/surveillance_frame.h"

namespace tma::dds {

/// Empty when the message fits the IDL bounds, else what does not.
std::string check_bounds(const FrameMessage& m);
/// Precondition: check_bounds(m) is empty.
tma_idl::SurveillanceFrame to_idl(const FrameMessage& m);
FrameMessage from_idl(const tma_idl::SurveillanceFrame& f);

} // namespace tma::dds
