#pragma once
/// @file advisory_service.hpp
/// @brief tma-advisord: subscribes to aircraft states, keeps the traffic picture, solves
/// every update interval within a time budget and publishes one advisory per active
/// aircraft and a ServiceStatus (issue 5). Every active aircraft gets an advisory every
/// interval: when the solve fails or is not done by the publication deadline, the previous
/// plan shifted to now (or "hold") is published, flagged.
///
/// The DDS reader threads only copy samples into the picture; the controller runs on the
/// SolveWorker's thread; this class's run() is the update loop.
#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "adapters/dds/domain.hpp"
#include "adapters/dds/endpoints.hpp"
#include "advisory_builder.hpp"
#include "aircraft_types.hpp"
#include "frame_queue.hpp"
#include "plan_book.hpp"
#include "service_config.hpp"
#include "solve_worker.hpp"
#include "stop_signal.hpp"
#include "traffic_picture.hpp"

namespace tma::service {

struct ServiceOptions {
  std::optional<std::uint64_t> max_updates;  ///< stop after this many updates (tests)
};

class AdvisoryService {
 public:
  using UpdateObserver = std::function<void(const dds::StatusMessage&)>;

  /// Builds everything (performance table, controller, DDS entities); throws on a bad
  /// setting or a DDS failure, naming what.
  AdvisoryService(ServiceConfig config, ServiceOptions options, StopSignal& stop, UpdateObserver on_update = {});
  ~AdvisoryService();

  /// The update loop; returns when stopped (or after max_updates).
  void run();

 private:
  void run_realtime();
  void run_lockstep();
  /// Logs the aircraft that started or stopped coasting since the last update (`now`: the
  /// ids coasting in update k).
  void log_coasting_changes(std::uint32_t k, std::vector<std::string> now);
  /// One update: solve (or fall back), publish advisories and status.
  /// `new_run`: a lockstep source started a new run, so no plan of the last one is shifted
  /// or warm-started.
  void update(std::uint32_t k, const std::vector<Track>& tracks, std::optional<SteadyTime> budget_end,
              std::optional<SteadyTime> publish_by, bool new_run);
  std::vector<ActiveAircraft> controller_input(const std::vector<Track>& tracks) const;
  void publish(std::vector<dds::AdvisoryMessage>& advisories);
  void fill_sources(dds::StatusMessage& status) const;
  bool wait_for_first_sample();

  ServiceConfig config_;
  ServiceOptions options_;
  StopSignal& stop_;
  UpdateObserver on_update_;
  AircraftTypes types_;
  real departure_runway_chi_rad_ = 0;
  std::unique_ptr<SolveWorker> worker_;
  std::unique_ptr<AdvisoryBuilder> builder_;
  PlanBook plans_;
  std::vector<std::string> advised_;  ///< ids advised last update (to dispose the ones that left)
  std::vector<std::string> coasting_;  ///< ids coasting last update, sorted (log_coasting_changes)
  std::uint64_t updates_done_ = 0;
  std::uint64_t missed_ticks_ = 0;
  bool warned_busy_ = false;
  // Written by the states reader's thread (on_refused), read by the update loop.
  std::atomic<std::uint32_t> dds_refused_{0};
  std::atomic<std::uint32_t> dds_lost_{0};
  std::atomic<std::uint32_t> incompatible_writers_{0};  ///< state writers the strict reader could not match
  std::atomic<std::uint32_t> lenient_writers_{0};       ///< of them, those heard through the lenient reader
  std::atomic<bool> warned_refused_{false};

  // Fed by the DDS readers; declared before them so that they outlive the readers.
  std::unique_ptr<TrafficPicture> picture_;
  FrameQueue frames_;

  // DDS entities last: destroyed first, the domain after its endpoints.
  std::unique_ptr<dds::Domain> domain_;
  std::unique_ptr<dds::Writer<dds::AdvisoryMessage>> advisories_;
  std::unique_ptr<dds::Writer<dds::StatusMessage>> status_;
  std::unique_ptr<dds::Reader<dds::StateMessage>> states_;
  std::unique_ptr<dds::Reader<dds::FrameMessage>> frame_reader_;
};

} // namespace tma::service
