#pragma once
/// @file replay_feed.hpp
/// @brief tma-replay's DDS side (RAII): one participant and the AircraftState writer, with
/// the Deadline a flight keeps: one sample every interval / K of wall time.
#include <chrono>
#include <memory>
#include <string>

#include "adapters/dds/domain.hpp"
#include "adapters/dds/endpoints.hpp"

namespace tma::tools {

struct FeedSettings {
  int domain = 0;
  std::string qos_file;
  std::string network = "host";  ///< loopback | host (dds::participant_profile_for_network)
  std::string security_dir;      ///< DDS-Security material (scripts/dds-security.sh); empty: off
  std::string states_topic;
  /// Offered per-aircraft Deadline: the interval in wall time (interval / K). The service's
  /// reader asks for 1.5 of its own wall interval, so with the same interval and rate the two
  /// match; a longer offer would not match at all. At the recorded sampling the replay
  /// offers the same and misses it between samples (Fast DDS only counts that).
  double deadline_s = 10.0;
};

class ReplayFeed {
 public:
  /// Throws std::runtime_error naming the QoS file or profile on a DDS failure.
  explicit ReplayFeed(const FeedSettings& settings);
  /// The writer before the participant.
  ~ReplayFeed();
  ReplayFeed(const ReplayFeed&) = delete;
  ReplayFeed& operator=(const ReplayFeed&) = delete;

  dds::Writer<dds::StateMessage>& states() { return *states_; }

 private:
  std::unique_ptr<dds::Domain> domain_;
  std::unique_ptr<dds::Writer<dds::StateMessage>> states_;
};

} // namespace tma::tools
