#pragma once
/// @file cyclone_client.hpp
/// @brief A third-party client of the advisory service on Eclipse Cyclone DDS (C API, types
/// from Cyclone's idlc on the project's idl/*.idl), written from docs/dds-interface.md: it
/// reads advisories, aircraft states and service status, and publishes states of its own,
/// once with the QoS the interface asks for and once with Cyclone's defaults. Everything it
/// sees is recorded with its arrival time for the test to judge. Single-threaded: the owner
/// calls poll() in its loop.
#include <dds/dds.h>

#include <chrono>
#include <map>
#include <string>
#include <vector>

#include "advisory.h"
#include "aircraft_state.h"
#include "service_status.h"

namespace tma::interop {

using Clock = std::chrono::steady_clock;

/// One advisory as received: its id and update, and the first field that was not finite
/// (empty when every value decoded finite).
struct ReceivedAdvisory {
  std::string id;
  std::uint32_t update = 0;
  std::string non_finite;
  Clock::time_point at;
};

/// An instance that went away on the client's side, and how (the DDS instance state).
struct Gone {
  dds_instance_state_t state = DDS_IST_ALIVE;
  Clock::time_point at;
};

/// The last valid state sample of one aircraft.
struct LastState {
  double time_s = 0;
  Clock::time_point at;
};

class CycloneClient {
 public:
  /// A participant on `domain` with its readers and writers; throws std::runtime_error with
  /// Cyclone's error text when an entity cannot be created.
  /// `state_deadline_s`: the Deadline its compliant states writer offers (wall seconds).
  CycloneClient(int domain, double state_deadline_s);
  ~CycloneClient();
  CycloneClient(const CycloneClient&) = delete;
  CycloneClient& operator=(const CycloneClient&) = delete;

  /// Takes every sample available on the three readers, waiting at most `wait` for the first.
  void poll(std::chrono::milliseconds wait);

  /// Writes a state with the interface's QoS (tma_states_writer), or with Cyclone's default
  /// QoS; false when Cyclone refused it.
  bool write_state(const tma_idl_AircraftState& s);
  bool write_state_default_qos(const tma_idl_AircraftState& s);
  /// Disposes of (then unregisters) an aircraft of the compliant writer, as a source does
  /// when it lands or leaves.
  bool dispose_state(const std::string& id);

  std::vector<ReceivedAdvisory> advisories;
  std::map<std::string, Gone> advisories_gone;
  std::map<std::string, LastState> states;  ///< every aircraft heard on the states topic
  std::map<std::string, Gone> states_gone;
  std::vector<tma_idl_ServiceStatus> statuses;  ///< copies without the source_status sequence

 private:
  void take_advisories();
  void take_states();
  void take_statuses();

  dds_entity_t participant_ = 0;
  dds_entity_t waitset_ = 0;
  dds_entity_t advisory_reader_ = 0, state_reader_ = 0, status_reader_ = 0;
  dds_entity_t state_writer_ = 0, default_state_writer_ = 0;
};

/// Where a non-finite value is in `a` ("next.thrust_n", "trajectory[3].x_m"), empty if none.
std::string first_non_finite(const tma_idl_Advisory& a);

}  // namespace tma::interop
