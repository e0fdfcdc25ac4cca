#pragma once
/// @file mpc_controller.hpp
/// @brief The MPC rolling window (report 3.10): each update builds the problem of the
/// aircraft active now, solves it with SMC, and keeps each aircraft's plan so the next
/// update can warm-start from it shifted one step.
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "airport.hpp"
#include "landing_sequence.hpp"
#include "objective.hpp"
#include "rollout_backend.hpp"
#include "smc_optimiser.hpp"
#include "wind_field.hpp"
#include "wind_settings.hpp"

namespace tma {

/// An aircraft as the controller receives it at an update.
struct ActiveAircraft {
  std::string id;
  Role role = Role::Arrival;
  AircraftState state;
  int perf_index = 0;            ///< into the controller's performance table
  real desired_bearing_rad = 0;  ///< departures, CCW from east
  real target_alt_m = 10000.0f;
  real target_tas_mps = 128.6f;
  bool emergency = false;  ///< declared: first in the landing sequence (landing_sequence.hpp)
};

/// The advice for one aircraft.
struct AircraftPlan {
  std::string id;
  std::vector<Control> controls;          ///< [H]; controls[0] is applied now
  std::vector<AircraftState> predicted;   ///< [H] nominal-wind prediction
  CostBreakdown costs;                    ///< per-term costs of the nominal prediction
  bool feasible = false;                  ///< nonzero weight in the chosen particle
  bool predicted_landing = false;
  /// Arrivals, with the landing sequence on: its place, times in s from this update.
  std::optional<SequenceSlot> sequence;
};

struct UpdateResult {
  BackendStatus status;
  std::vector<AircraftPlan> plans;  ///< in the order of the input aircraft
  int iterations_done = 0;
  bool stopped_early = false;
  long long rollouts = 0;
  double solve_ms = 0;
  int infeasible_aircraft = 0;
};

class MpcController {
 public:
  MpcController(ModelSettings model, SmcSettings smc, std::vector<PerformanceParams> perf_table,
                RunwayFrame arrival_runway, const WindSettings& wind, std::unique_ptr<RolloutBackend> backend);

  /// Solves one update for the given aircraft. Aircraft absent from `aircraft` are
  /// forgotten (landed, exited).
  UpdateResult update(std::uint32_t update_index, const std::vector<ActiveAircraft>& aircraft,
                      std::optional<SteadyTime> deadline = std::nullopt);

  /// Forgets every previous plan: the next update warm-starts nobody, as the first one (a
  /// new run of a lockstep source, whose aircraft may have the last run's ids).
  void forget_plans() {
    previous_.clear();
    if (sequencer_) sequencer_->clear();
  }

  /// Turns the landing sequence on (settings.enabled) or off; see landing_sequence.hpp.
  void set_sequencing(const SequencingSettings& settings);

  /// The previous plan of an aircraft shifted by `steps` (last control repeated), if any.
  std::optional<std::vector<Control>> shifted_plan(const std::string& id, int steps) const;

  const ModelSettings& model() const { return model_; }
  const SmcSettings& smc() const { return smc_; }
  const RolloutBackend& backend() const { return *backend_; }

 private:
  ModelSettings model_;
  SmcSettings smc_;
  std::vector<PerformanceParams> perf_table_;
  RunwayFrame arrival_runway_;
  WindField wind_;  ///< built once: its Cholesky factors serve every update
  std::unique_ptr<RolloutBackend> backend_;
  std::map<std::string, std::vector<Control>> previous_;
  std::optional<LandingSequencer> sequencer_;

  /// Each arrival's place in the landing sequence at `now_s` (empty when it is off), and
  /// the distance to go each task's path must have for it (problem.sequence_distance_m).
  std::vector<std::optional<SequenceSlot>> sequence_arrivals(const std::vector<ActiveAircraft>& aircraft, real now_s,
                                                             std::vector<real>& sequence_distance_m);
};

} // namespace tma
