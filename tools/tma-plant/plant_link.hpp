#pragma once
/// @file plant_link.hpp
/// @brief tma-plant's DDS side (RAII): states and frames out; advisories, status and the
/// service's liveliness in, into an AdvisoryInbox.
#include <chrono>
#include <memory>
#include <optional>

#include "adapters/dds/domain.hpp"
#include "adapters/dds/endpoints.hpp"
#include "advisory_inbox.hpp"
#include "plant_run.hpp"

namespace tma::plant {

class PlantLink {
 public:
  /// `wall_interval_s`: the step in wall time (real time), for the Deadline QoS; none in
  /// lockstep, which the service paces. Throws std::runtime_error on a DDS failure.
  PlantLink(const PlantRunOptions& options, std::optional<double> wall_interval_s, AdvisoryInbox& inbox);
  /// Readers first (they feed the inbox), then writers, then the participant.
  ~PlantLink();
  PlantLink(const PlantLink&) = delete;
  PlantLink& operator=(const PlantLink&) = delete;

  /// Waits until the service reads our states (and frames, in lockstep) and writes
  /// advisories and status; `state_readers`: readers of the states to wait for (the
  /// service and any display or recorder that must see the first state).
  bool wait_for_service(std::chrono::milliseconds timeout, bool lockstep, int state_readers);

  dds::Writer<dds::StateMessage>& states() { return *states_; }
  dds::Writer<dds::FrameMessage>& frames() { return *frames_; }

 private:
  std::unique_ptr<dds::Domain> domain_;
  std::unique_ptr<dds::Writer<dds::StateMessage>> states_;
  std::unique_ptr<dds::Writer<dds::FrameMessage>> frames_;
  std::unique_ptr<dds::Reader<dds::AdvisoryMessage>> advisories_;
  std::unique_ptr<dds::Reader<dds::StatusMessage>> status_;
};

} // namespace tma::plant
