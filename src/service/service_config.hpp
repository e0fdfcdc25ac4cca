#pragma once
/// @file service_config.hpp
/// @brief Settings of tma-advisord (`config/service/*.yaml`): airport, solver profile and
/// prediction wind, the update clock, the traffic picture's limits and the DDS wiring. Read
/// strictly (unknown keys and out-of-range values name the file, key and range).
#include <cstdint>
#include <string>

#include "adapters/config/solver_config.hpp"
#include "core/airport.hpp"
#include "core/wind_settings.hpp"
#include "traffic_picture.hpp"

namespace tma::service {

/// How updates are timed.
enum class ClockMode {
  /// On the service's own drift-free clock, every update interval / rate, phase-locked to the
  /// first sample received; the solve has a time budget.
  Realtime,
  /// On the source's frames: an update runs when a frame and all its states are in, with no
  /// time budget, so a run is reproducible (tma-plant --lockstep; tests).
  Lockstep,
};

struct ClockSettings {
  ClockMode mode = ClockMode::Realtime;
  /// K: the clock runs K times faster than real time (simulation). The update interval, the
  /// DDS deadlines and the staleness limit in wall time all scale by 1/K (SPEC).
  double rate = 1.0;
  /// The optimiser stops iterating once this fraction of the interval has passed (anytime).
  double budget_fraction = 0.6;
  /// A solve not finished by this fraction of the interval is replaced by fallback
  /// advisories (ARCHITECTURE decision 5): the rest of the interval is for publication.
  double publish_fraction = 0.9;
  /// The first tick comes this fraction of an interval after the first sample, so updates
  /// start just after a source that sends on its own cycle has sent.
  double phase_fraction = 0.05;
  /// Lockstep: how long to wait for the states a frame lists before solving without them.
  double frame_wait_s = 10.0;
};

struct TopicNames {
  std::string states = "tma/aircraft_states";
  std::string frames = "tma/surveillance_frames";
  std::string advisories = "tma/advisories";
  std::string status = "tma/service_status";
};

/// dds.security: DDS-Security on every participant of the deployment (off by default).
struct DdsSecuritySettings {
  bool enabled = false;
  /// The folder scripts/dds-security.sh made (resolved relative to the config file); the
  /// service takes its "service" role, tma-display (which follows this file) "display".
  std::string dir;
};

struct DdsSettings {
  int domain = 0;
  std::string qos_file;  ///< resolved relative to the config file
  std::string network = "host";  ///< loopback | host: the participant profile (dds::kNetworks)
  TopicNames topics;
  DdsSecuritySettings security;
};

struct ServiceConfig {
  std::string name = "tma-advisord";
  std::string file;
  Airport airport;
  std::string solver_path;
  config::SolverConfig solver;  ///< the update interval is its mpc.dt_s (report 3.10)
  WindSettings wind;            ///< the prediction model's wind
  std::string openap_dir;       ///< empty: the built-in A320, and surrogates of it
  ClockSettings clock;
  PictureSettings picture;
  DdsSettings dds;

  /// Update interval of the model (s, model time).
  double interval_s() const { return solver.model.dt_s; }
  /// The same in wall time: interval / rate.
  double wall_interval_s() const { return solver.model.dt_s / clock.rate; }
};

/// Reads a service file; throws config::ConfigError naming the file and key.
ServiceConfig load_service_config(const std::string& path);

/// Replaces the solver profile (a command-line override), keeping the airport's TMA radius.
void use_solver_profile(ServiceConfig& config, const std::string& solver_path);

} // namespace tma::service
