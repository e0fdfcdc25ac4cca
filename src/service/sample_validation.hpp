#pragma once
/// @file sample_validation.hpp
/// @brief Checks of one surveillance sample's own values (ARCHITECTURE decision 7): a sample
/// that fails is rejected and counted, never passed to the solver. Checks that need the
/// aircraft's history (time going backwards, staleness, callsign) are the traffic picture's.
#include <optional>
#include <string>

#include "adapters/dds/messages.hpp"

namespace tma::service {

/// Why a sample was rejected; the order of RejectionCounts in idl/service_status.idl.
/// Future: ahead of the service's clock (source_clock.hpp). SourceLimit: the source is over
/// a limit (source_book.hpp). OtherSource: the id is held by another live source.
/// Implausible: inside the absolute ranges but not for an aircraft in that phase of flight.
enum class RejectReason : int {
  NotFinite = 0, OutOfRange, TimeBackwards, Stale, CallsignChanged, Malformed, Future, SourceLimit, OtherSource,
  Implausible
};
constexpr int kRejectReasons = 10;
const char* reject_reason_name(RejectReason r);

/// Plausible values for any aircraft in a TMA (wider than the model's envelope: an aircraft
/// outside the envelope must still be advised, only impossible values are rejected).
struct SampleLimits {
  double horizontal_m = 200000.0;  ///< |x|, |y| from the ARP
  double z_min_m = -500.0;         ///< above field elevation (a field above the ARP's datum)
  double z_max_m = 20000.0;
  double tas_min_mps = 20.0;       ///< below this it is not flying
  double tas_max_mps = 350.0;
  double mass_min_kg = 1000.0;
  double mass_max_kg = 700000.0;
};

struct Rejection {
  RejectReason reason;
  std::string detail;  ///< e.g. "mass_kg -5 outside [1000, 700000]"
};

/// The first failed check of a sample's own values, or none.
std::optional<Rejection> check_sample_values(const dds::StateMessage& m, const SampleLimits& limits);

} // namespace tma::service
