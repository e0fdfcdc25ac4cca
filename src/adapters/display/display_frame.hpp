#pragma once
/// @file display_frame.hpp
/// @brief What the controller display shows at one update, in SI and the model frame: the
/// aircraft with their advice and predicted tracks, the service's status and the predicted
/// conflicts. Both sources (a finished run played back, the live DDS topics) fill it; the
/// JSON writer (display_json.hpp) turns it into feet, knots and compass degrees.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/aircraft_state.hpp"
#include "core/objective.hpp"

namespace tma::display {

/// One point of a predicted track (model frame, SI).
struct PredictedPoint {
  double time_s = 0;
  double x_m = 0;
  double y_m = 0;
  double z_m = 0;
};

/// One step of an advised plan: the control over it and the state at its end.
struct PlanStep {
  double time_s = 0;
  Control control;
  AircraftState state;
};

/// The advisory's flags (idl/advisory.idl), as a controller reads them.
struct AdviceFlags {
  bool fallback = false;
  bool surrogate_type = false;
  bool no_feasible_plan = false;
  bool input_rejected = false;
  bool predicted_conflict = false;
  bool coasted = false;
};

/// An arrival's place in the service's landing sequence (idl/advisory.idl LandingSlot);
/// number 0: none.
struct LandingAdvice {
  int number = 0;
  std::string runway;
  double delay_s = 0;
  char wake_category = 'M';
  std::string priority;  ///< none | low_fuel | emergency
};

/// The advice for the next interval in controller terms, and the whole plan.
struct Advice {
  std::uint32_t update = 0;      ///< the service's update that made it
  double heading_deg = 0;        ///< compass, true
  double altitude_ft = 0;
  double speed_kt = 0;           ///< TAS
  double vertical_rate_fpm = 0;
  AdviceFlags flags;
  std::string plan_source;       ///< solved | shifted | hold
  std::string performance_type;  ///< the model flown (a surrogate's name)
  int iterations = 0;
  CostBreakdown costs;
  std::vector<PlanStep> plan;
  LandingAdvice landing;
};

struct DisplayAircraft {
  std::string id;
  std::string callsign;
  std::string type;
  Role role = Role::Arrival;
  AircraftState state;
  double ground_speed_mps = 0;   ///< from the last two positions; the TAS when there is one
  double vertical_rate_mps = 0;
  bool infeasible_plan = false;  ///< the plan it flew had no feasible particle (playback)
  std::optional<Advice> advice;
  /// Where it is predicted to be: the advisory's trajectory, or (no advisory) its state
  /// flown straight on, which `dead_reckoned` says.
  std::vector<PredictedPoint> predicted;
  bool dead_reckoned = false;
};

/// Samples rejected since start, by reason (name, count); only reasons with a count.
struct RejectedCount {
  std::string reason;
  std::uint32_t count = 0;
};

/// The service's health at this update (ServiceStatus), with running totals.
struct DisplayStatus {
  std::uint32_t update = 0;
  double solve_ms = 0;            ///< < 0: not known (a played-back run keeps no solve times)
  double budget_ms = 0;          ///< 0: no budget (lockstep, playback)
  bool deadline_met = true;
  std::uint32_t updates_seen = 0;     ///< updates this display has heard of
  std::uint32_t deadlines_met = 0;    ///< of those, met
  int fallback_advisories = 0;
  int infeasible_aircraft = 0;
  int predicted_conflicts = 0;
  int active_aircraft = 0;
  std::string backend;
  std::vector<RejectedCount> rejected;
};

/// A pair predicted to lose separation: the first predicted instant at which both are
/// closer than the lateral and the vertical minimum.
struct ConflictPair {
  std::string a;
  std::string b;
  double time_s = 0;
  double lateral_m = 0;
  double vertical_m = 0;
};

struct DisplayFrame {
  std::uint32_t update = 0;  ///< the service's update (live) or the run's step (playback)
  double time_s = 0;         ///< the picture's time, the source's clock
  std::vector<DisplayAircraft> aircraft;
  std::optional<DisplayStatus> status;  ///< empty: no status came with this frame
  std::vector<ConflictPair> conflicts;
};

} // namespace tma::display
