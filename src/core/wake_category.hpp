#pragma once
/// @file wake_category.hpp
/// @brief ICAO wake turbulence categories and the approach separation they need (ICAO Doc
/// 4444, 4.9.1 and 8.7.3.4): the landing sequence (landing_sequence.hpp) spaces arrivals at
/// the threshold by these distances.
#include "constants.hpp"

namespace tma {

/// ICAO wake turbulence category (Doc 4444 4.9.1): Light up to 7,000 kg MTOW, Medium below
/// 136,000 kg, Heavy from 136,000 kg, Super for the A380 (a designation, not a mass band).
enum class WakeCategory : int { Light = 0, Medium = 1, Heavy = 2, Super = 3 };

/// The category by maximum take-off mass, where the data give none: OpenAP's files carry
/// only the MTOW. Super is the one type heavier than 500 t in service (A388, 575 t).
inline WakeCategory wake_category_from_mtow(real mtow_kg) {
  if (mtow_kg >= 500000.0f) return WakeCategory::Super;
  if (mtow_kg >= 136000.0f) return WakeCategory::Heavy;
  if (mtow_kg > 7000.0f) return WakeCategory::Medium;
  return WakeCategory::Light;
}

inline const char* wake_category_name(WakeCategory c) {
  switch (c) {
    case WakeCategory::Light: return "L";
    case WakeCategory::Medium: return "M";
    case WakeCategory::Heavy: return "H";
    case WakeCategory::Super: return "J";
  }
  return "?";
}

/// The wake turbulence distance a follower keeps behind a leader on approach (Doc 4444
/// 8.7.3.4, in NM): behind a Super, 6 / 7 / 8 for Heavy / Medium / Light (and the radar
/// minimum for another Super); behind a Heavy, 4 / 5 / 6 for Heavy / Medium / Light;
/// behind a Medium, 5 for a Light; 0 otherwise (the radar minimum applies alone).
inline real wake_separation_m(WakeCategory leader, WakeCategory follower) {
  constexpr real kNm = 1852.0f;
  if (leader == WakeCategory::Super) {
    if (follower == WakeCategory::Heavy) return 6.0f * kNm;
    if (follower == WakeCategory::Medium) return 7.0f * kNm;
    if (follower == WakeCategory::Light) return 8.0f * kNm;
    return 0.0f;
  }
  if (leader == WakeCategory::Heavy) {
    if (follower == WakeCategory::Heavy) return 4.0f * kNm;
    if (follower == WakeCategory::Medium) return 5.0f * kNm;
    if (follower == WakeCategory::Light) return 6.0f * kNm;
    return 0.0f;
  }
  if (leader == WakeCategory::Medium && follower == WakeCategory::Light) return 5.0f * kNm;
  return 0.0f;
}

}  // namespace tma
