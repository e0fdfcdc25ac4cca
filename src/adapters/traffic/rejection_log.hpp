#pragma once
/// @file rejection_log.hpp
/// @brief Counts of rejected records and points per reason, with the first few messages
/// (ARCHITECTURE decision 7: bad input is rejected and counted, never a crash).
#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace tma::traffic {

/// Why a record, a point, a whole track, or (NonFiniteOptional) one value was dropped.
enum class Reject : std::uint8_t {
  // Reading.
  UnreadableFile,         ///< a file that cannot be opened, decompressed or parsed at all
  MalformedRecord,        ///< a record that is not valid JSON / CSV (e.g. truncated)
  MissingField,           ///< a required key or column is absent or empty
  BadNumber,              ///< a value that does not parse as a number
  NonFiniteValue,         ///< NaN or infinity in a required value (time, position): record dropped
  NonFiniteOptional,      ///< NaN or infinity in an optional value: the value becomes unknown,
                          ///< the record is kept (the Heathrow file writes -Inf for some rates)
  BadTime,                ///< a timestamp that does not parse
  CoordinateOutOfRange,   ///< latitude outside [-90, 90] or longitude outside [-180, 180]
  UnknownAltitudeSuffix,  ///< SWIM altitude with a suffix other than C or T
  ArrayLengthMismatch,    ///< SWIM arrays of different lengths: the extra entries
  MissingTrackFile,       ///< a flight record without its track file
  ApproachTimeMismatch,   ///< a SWIM approach file whose times do not fit its track: not merged
  // Cleaning.
  DuplicateTime,          ///< a second point at the same time
  HorizontalJump,         ///< implied ground speed beyond what an aircraft can fly
  VerticalJump,           ///< implied vertical rate beyond what an aircraft can fly
  AltitudeOutOfRange,     ///< the value becomes unknown, the point stays
  GroundSpeedOutOfRange,  ///< the value becomes unknown, the point stays
  UnfilledAltitude,       ///< no altitude, and no measured altitude on both sides to fill from
  TooFewPoints,           ///< a track left with fewer points than cleaning needs
};
constexpr std::size_t kRejectReasonCount = static_cast<std::size_t>(Reject::TooFewPoints) + 1;

const char* to_string(Reject reason);

class RejectionLog {
 public:
  /// Keeps the first `max_messages` messages; counts every rejection.
  explicit RejectionLog(std::size_t max_messages = 20) : max_messages_(max_messages) {}

  /// Counts one rejection. The message names the file and line or record, or the flight
  /// and time.
  void add(Reject reason, std::string message);
  void merge(const RejectionLog& other);

  std::size_t count(Reject reason) const { return counts_[static_cast<std::size_t>(reason)]; }
  std::size_t total() const;
  const std::vector<std::string>& messages() const { return messages_; }
  /// "bad number 3, duplicate time 1", or "none".
  std::string summary() const;

 private:
  std::array<std::size_t, kRejectReasonCount> counts_{};
  std::vector<std::string> messages_;
  std::size_t max_messages_;
};

} // namespace tma::traffic
