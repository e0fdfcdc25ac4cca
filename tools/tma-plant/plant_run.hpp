#pragma once
/// @file plant_run.hpp
/// @brief tma-plant's loop: the core Plant (the plant of tma-sim) over DDS. Each step it
/// publishes the flying aircraft's states and a frame, then flies every aircraft by the
/// advisory it has for that step (hold when it has none), and disposes the aircraft that
/// landed or left.
///
/// Lockstep: after publishing it waits for the advisories of that very update, so the
/// controller sees exactly tma-sim's inputs and the run reproduces tma-sim bit for bit.
/// Real time: it steps on its own drift-free clock (interval / rate) and flies whatever
/// advisory covers the step, as real traffic would.
#include <cstdint>
#include <ostream>
#include <string>
#include <vector>

#include "adapters/dds/messages.hpp"
#include "core/plant_result.hpp"
#include "plant_setup.hpp"
#include "service/service_config.hpp"
#include "service/stop_signal.hpp"

namespace tma::plant {

struct PlantRunOptions {
  int domain = 0;
  std::string qos_file;
  std::string network = "host";  ///< loopback | host (dds::participant_profile_for_network)
  /// DDS-Security material (scripts/dds-security.sh), role "source"; empty: security off.
  std::string security_dir;
  service::TopicNames topics;
  bool lockstep = false;
  double rate = 1.0;                ///< real time: K times faster than real time
  double wait_service_s = 30.0;     ///< at start: how long to wait for the service to match
  /// At start: readers of the states topic to wait for (the service, and displays or
  /// recorders that must see the first state).
  int wait_readers = 1;
  double step_timeout_s = 120.0;    ///< lockstep: how long to wait for one update's advisories
  bool quiet = false;               ///< no per-step lines
};

/// The advisory an aircraft flew one step by, as the plant received it (advisories.csv):
/// what a controller display should have shown for that aircraft at that update.
struct FlownAdvisory {
  int step = 0;
  double time_s = 0;             ///< the step's start
  std::string id;
  std::uint32_t update = 0;      ///< the service's update that advised it
  dds::ControllerTerms terms;
  dds::AdvisoryFlags flags;
};

struct PlantRunResult {
  SimResult result;
  std::vector<FlownAdvisory> advisories;  ///< one an aircraft-step flown by an advisory
  int unadvised_steps = 0;   ///< aircraft-steps flown on "hold" for want of an advisory
  int timeouts = 0;          ///< lockstep: updates whose advisories did not all come in time
  bool service_found = true;
  bool stopped = false;      ///< by SIGINT/SIGTERM
  std::string service_backend;  ///< as the service's status said
  /// Lockstep: per step, wall ms from its frame written to all its advisories and status in.
  std::vector<double> round_trip_ms;
};

/// Writes `advisories` as CSV: step, time_s, id, update, the controller terms and flags.
void write_advisories_csv(const std::string& path, const std::vector<FlownAdvisory>& advisories);

PlantRunResult run_plant(const PlantSetup& setup, const PlantRunOptions& options, service::StopSignal& stop,
                         std::ostream& out);

} // namespace tma::plant
