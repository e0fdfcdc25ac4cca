#pragma once
/// @file messages.hpp
/// @brief The messages of the advisory service in core terms (SI, model frame, std types):
/// what the converters turn IDL samples into and out of. Code outside src/adapters/dds sees
/// only these, never a generated type or a Fast DDS header.
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "core/aircraft_state.hpp"
#include "core/landing_sequence.hpp"
#include "core/objective.hpp"

namespace tma::dds {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// Bounds of the IDL types (idl/*.idl); a message beyond them cannot be written.
struct IdlBounds {
  static constexpr std::size_t id_chars = 16;  ///< names: service, frame source
  /// Aircraft ids (the AircraftState and Advisory key, frame ids): 11 so that the key's CDR
  /// form fits the 16-byte key hash and other vendors accept disposals (idl/aircraft_state.idl).
  static constexpr std::size_t aircraft_id_chars = 11;
  static constexpr std::size_t callsign_chars = 8;
  static constexpr std::size_t icao_type_chars = 8;
  static constexpr std::size_t runway_chars = 8;
  static constexpr std::size_t backend_chars = 16;
  static constexpr std::size_t trajectory_steps = 32;  ///< = kMaxHorizon
  static constexpr std::size_t frame_aircraft = 64;    ///< = kMaxAircraft
  static constexpr std::size_t source_chars = 32;
  static constexpr std::size_t status_sources = 16;
};

enum class StateSource : int { Replay = 0, Simulation = 1, Live = 2 };

/// Flight-plan data of a departure (targets of the report's departure cost).
struct FlightIntent {
  real desired_bearing_rad = std::numeric_limits<real>::quiet_NaN();  ///< CCW from east; NaN unknown
  real target_alt_m = 10000.0f;
  real target_tas_mps = 128.6f;
};

/// An arrival's intent: none of the departure's fields apply, so all are NaN on the wire
/// (docs/dds-interface.md, "Units, frames and NaN").
inline FlightIntent no_intent() {
  const real nan = std::numeric_limits<real>::quiet_NaN();
  return FlightIntent{nan, nan, nan};
}

/// One surveillance sample (idl/aircraft_state.idl).
struct StateMessage {
  std::string id;
  std::string callsign;
  std::string icao_type;
  Role role = Role::Arrival;
  int role_code = 0;           ///< the IDL enumerator as received (validation of unknown values)
  double time_s = 0;           ///< time of applicability, the source's clock
  double lat_deg = kNaN;       ///< geodetic position, NaN when the source has none
  double lon_deg = kNaN;
  double altitude_msl_m = kNaN;
  AircraftState state;         ///< model state: local x/y/z, TAS, heading chi, mass
  double vertical_rate_mps = 0;
  FlightIntent intent;
  StateSource source = StateSource::Simulation;
  bool emergency = false;  ///< declared: first in the landing sequence
  /// The DDS writer the sample came from (its GUID, hex), set by the reader; not written.
  std::string writer;
};

/// End of a frame of states (idl/surveillance_frame.idl).
struct FrameMessage {
  std::string source;
  std::uint64_t run = 0;  ///< the source's run (drawn at its start); frames count from 0 in each
  std::uint32_t frame = 0;
  double time_s = 0;
  std::vector<std::string> ids;  ///< in the source's order
};

/// Where an advisory's plan came from.
enum class PlanSource : int { Solved = 0, Shifted = 1, Hold = 2 };

/// One step of an advised plan: the control flown over it and the predicted state at its end.
struct PlanStepMessage {
  double time_s = 0;
  Control control;
  double thrust_n = 0;
  AircraftState state;
};

/// Controls of the next interval in a controller's terms.
struct ControllerTerms {
  double heading_deg = 0;
  double altitude_ft = 0;
  double speed_kt = 0;
  double vertical_rate_fpm = 0;
};

struct AdvisoryFlags {
  bool predicted_conflict = false;
  bool no_feasible_plan = false;
  bool fallback = false;
  bool input_rejected = false;
  bool surrogate_type = false;
  bool stopped_early = false;
  bool coasted = false;  ///< planned from its last state flown on (Track::coasting)
};

/// The advice for one aircraft (idl/advisory.idl).
/// An arrival's place in the landing sequence (idl/advisory.idl LandingSlot); number 0: none.
struct LandingSlotMessage {
  int number = 0;
  std::string runway;
  double threshold_time_s = 0;  ///< the source's clock
  double delay_s = 0;
  char wake_category = 'M';
  SequencePriority priority = SequencePriority::None;
};

struct AdvisoryMessage {
  std::string id;
  std::string callsign;
  std::uint32_t update = 0;
  double valid_from_s = 0;
  double step_s = 0;
  PlanSource plan_source = PlanSource::Solved;
  ControllerTerms terms;
  std::vector<PlanStepMessage> trajectory;  ///< the horizon; trajectory[0] is the next interval
  CostBreakdown costs;
  AdvisoryFlags flags;
  int iterations = 0;
  std::string performance_type;
  LandingSlotMessage landing;  ///< arrivals: the landing sequence
};

/// Samples rejected since start, per reason.
struct RejectionCounts {
  std::uint32_t not_finite = 0;
  std::uint32_t out_of_range = 0;
  std::uint32_t time_backwards = 0;
  std::uint32_t stale = 0;
  std::uint32_t callsign_changed = 0;
  std::uint32_t malformed = 0;
  std::uint32_t future = 0;
  std::uint32_t source_limit = 0;
  std::uint32_t other_source = 0;
  std::uint32_t implausible = 0;
};

/// One state source (idl/service_status.idl SourceStatus).
struct SourceStatusMessage {
  std::string source;
  std::uint32_t aircraft = 0;
  std::uint32_t accepted = 0;
  std::uint32_t rejected = 0;
  std::uint32_t over_limit_rejected = 0;
  std::uint32_t future = 0;
  bool over_limit = false;
  bool on_probation = false;
};

/// One update's health (idl/service_status.idl).
struct StatusMessage {
  std::string service;
  std::uint32_t update = 0;
  double picture_time_s = 0;
  double solve_ms = 0;
  double budget_ms = 0;
  int iterations = 0;
  bool deadline_met = true;
  bool stopped_early = false;
  std::string backend;
  int active_aircraft = 0;
  int advisories = 0;
  int solved_advisories = 0;
  int fallback_advisories = 0;
  int held_over_capacity = 0;
  int unadvised_aircraft = 0;
  int coasting_aircraft = 0;  ///< advised from their last state flown on (Track::coasting)
  int infeasible_aircraft = 0;
  int predicted_conflicts = 0;
  int surrogate_aircraft = 0;
  std::uint32_t missed_ticks = 0;
  RejectionCounts rejected;
  std::uint32_t dds_rejected_samples = 0;
  std::uint32_t dds_lost_samples = 0;
  /// State writers whose offered QoS the strict states reader could not match.
  std::uint32_t incompatible_state_writers = 0;
  double update_interval_s = 0;  ///< source seconds; 0 in lockstep
  double clock_rate = 1;         ///< K: a writer's Deadline must be at most 1.5 interval / K wall seconds
  int sources = 0;
  int sources_over_limit = 0;
  std::vector<SourceStatusMessage> source_status;  ///< at most IdlBounds::status_sources
  /// Of incompatible_state_writers: those heard all the same, through the lenient reader.
  std::uint32_t lenient_state_writers = 0;
};

} // namespace tma::dds
