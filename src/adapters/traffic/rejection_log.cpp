#include "rejection_log.hpp"

namespace tma::traffic {

const char* to_string(Reject reason) {
  switch (reason) {
    case Reject::UnreadableFile: return "unreadable file";
    case Reject::MalformedRecord: return "malformed record";
    case Reject::MissingField: return "missing field";
    case Reject::BadNumber: return "bad number";
    case Reject::NonFiniteValue: return "non-finite value";
    case Reject::NonFiniteOptional: return "non-finite optional value (set unknown)";
    case Reject::BadTime: return "bad time";
    case Reject::CoordinateOutOfRange: return "coordinate out of range";
    case Reject::UnknownAltitudeSuffix: return "unknown altitude suffix";
    case Reject::ArrayLengthMismatch: return "array length mismatch";
    case Reject::MissingTrackFile: return "missing track file";
    case Reject::ApproachTimeMismatch: return "approach time mismatch";
    case Reject::DuplicateTime: return "duplicate time";
    case Reject::HorizontalJump: return "horizontal jump";
    case Reject::VerticalJump: return "vertical jump";
    case Reject::AltitudeOutOfRange: return "altitude out of range";
    case Reject::GroundSpeedOutOfRange: return "ground speed out of range";
    case Reject::UnfilledAltitude: return "unfilled altitude";
    case Reject::TooFewPoints: return "too few points";
  }
  return "unknown reason";
}

void RejectionLog::add(Reject reason, std::string message) {
  ++counts_[static_cast<std::size_t>(reason)];
  if (messages_.size() < max_messages_) {
    messages_.push_back(std::string(to_string(reason)) + ": " + std::move(message));
  }
}

void RejectionLog::merge(const RejectionLog& other) {
  for (std::size_t i = 0; i < kRejectReasonCount; ++i) counts_[i] += other.counts_[i];
  for (const std::string& m : other.messages_) {
    if (messages_.size() >= max_messages_) break;
    messages_.push_back(m);
  }
}

std::size_t RejectionLog::total() const {
  std::size_t n = 0;
  for (std::size_t c : counts_) n += c;
  return n;
}

std::string RejectionLog::summary() const {
  std::string out;
  for (std::size_t i = 0; i < kRejectReasonCount; ++i) {
    if (counts_[i] == 0) continue;
    if (!out.empty()) out += ", ";
    out += to_string(static_cast<Reject>(i));
    out += ' ';
    out += std::to_string(counts_[i]);
  }
  return out.empty() ? "none" : out;
}

} // namespace tma::traffic
