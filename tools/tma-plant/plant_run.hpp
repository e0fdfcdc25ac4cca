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

#include "core/plant_result.hpp"
#include "plant_setup.hpp"
#include "service/service_config.hpp"
#include "service/stop_signal.hpp"

namespace tma::plant {

struct PlantRunOptions {
  int domain = 0;
  std::string qos_file;
  service::TopicNames topics;
  bool lockstep = false;
  double rate = 1.0;                ///< real time: K times faster than real time
  double wait_service_s = 30.0;     ///< at start: how long to wait for the service to match
  double step_timeout_s = 120.0;    ///< lockstep: how long to wait for one update's advisories
  bool quiet = false;               ///< no per-step lines
};

struct PlantRunResult {
  SimResult result;
  int unadvised_steps = 0;   ///< aircraft-steps flown on "hold" for want of an advisory
  int timeouts = 0;          ///< lockstep: updates whose advisories did not all come in time
  bool service_found = true;
  bool stopped = false;      ///< by SIGINT/SIGTERM
  std::string service_backend;  ///< as the service's status said
};

PlantRunResult run_plant(const PlantSetup& setup, const PlantRunOptions& options, service::StopSignal& stop,
                         std::ostream& out);

} // namespace tma::plant
