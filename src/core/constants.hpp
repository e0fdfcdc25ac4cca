#pragma once
/// @file constants.hpp
/// @brief Physical constants and unit conversions (SI inside, ARCHITECTURE decision 8).

namespace tma {

/// Scalar used by the model on both backends (float32, as on the device).
using real = float;

constexpr real kG0 = 9.80665f;             ///< standard gravity, m/s^2
constexpr real kPi = 3.14159265358979f;    ///< pi
constexpr real kTwoPi = 6.28318530717959f; ///< 2 pi
constexpr real kDegToRad = kPi / 180.0f;
constexpr real kRadToDeg = 180.0f / kPi;
constexpr real kFtToM = 0.3048f;
constexpr real kKtToMps = 0.514444f;
constexpr real kNmToM = 1852.0f;

/// ISA sea-level values.
constexpr real kT0 = 288.15f;       ///< K
constexpr real kP0 = 101325.0f;     ///< Pa
constexpr real kRho0 = 1.225f;      ///< kg/m^3
constexpr real kRGas = 287.05287f;  ///< J/(kg K)
constexpr real kGammaAir = 1.4f;    ///< ratio of specific heats

} // namespace tma
