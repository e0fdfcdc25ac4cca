#pragma once
/// @file refly_scenario.hpp
/// @brief A recorded UTC window as a closed-loop scenario (issue 16, "Re-flying a window"):
/// every TMA passage active in the window becomes one simulated aircraft, entering where and
/// when it entered in the data, and keeps the recorded segment its simulated fuel is set
/// against.
///
/// - An arrival enters at its recorded TMA entry point (position, height, TAS, air heading),
///   at the MPC step nearest its entry time (step 0 is the window's start).
/// - A departure whose track starts inside the TMA (at SFO about 1,000 ft up) starts from the
///   departure runway (SPEC departure start) at the step of its first track point, its
///   recorded take-off; the plant's release rule holds it while that start is not clear.
///   Its desired bearing is where its track left the TMA (the runway heading if it did not).
/// - A flight already inside the TMA at the window's start (entry before it) enters at step
///   0 at its recorded state at the start (interpolated between the points around it).
/// - Types resolve through the performance catalogue (surrogates flagged); masses by SPEC:
///   departures at MTOW, arrivals at MTOW less 80 % of the fuel (no data set carries one).
/// - The recorded segment runs from the flight's simulated start to its TMA exit; for an
///   arrival that lands, to where it was first on final inside the landing envelope's
///   radius of the arrival runway's threshold (in front of it, within twice the envelope's
///   cone of the axis, course within 30 deg of the landing heading: the simulator lands it
///   there), unless asked for the whole passage. A downwind leg that passes inside that
///   radius does not end it.
/// - Departures aim at the height and speed their recording left the TMA with (see
///   ReflySettings::departure_targets_from_data).
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "adapters/performance/performance_catalog.hpp"
#include "adapters/traffic/passage_window.hpp"
#include "adapters/traffic/tma_clip.hpp"
#include "core/airport.hpp"
#include "core/model_settings.hpp"
#include "core/scenario.hpp"
#include "runway_use.hpp"

namespace tma::refly {

struct ReflySettings {
  double from_s = 0;  ///< window start, UTC s (inclusive)
  double to_s = 0;    ///< window end, UTC s (exclusive)
  /// Steps flown after the window's end so flights in the air then can finish; those that
  /// finish there are reported as not finished by the window's end.
  int grace_steps = 180;
  std::string arrival_runway;    ///< "" = the data's most used, else the airport file's
  std::string departure_runway;
  bool recorded_to_gate = true;  ///< arrivals' recorded segment ends at the landing gate
  /// Departures aim at the height and speed (within the envelope) their recording left the
  /// TMA with, so that F_s and F_1/F_2 cover the same climb; false: SPEC's targets
  /// (10,000 m, 128.6 m/s), which make a departure climb higher than recorded.
  bool departure_targets_from_data = true;
  RunwayMatchSettings runway_match;
};

enum class StartKind {
  TmaEntry,     ///< the recorded TMA entry point
  WindowStart,  ///< inside at the window's start: the recorded state then
  Runway,       ///< a departure from the runway at its recorded take-off time
};
const char* to_string(StartKind kind);

/// One simulated flight and what it is compared with; index i matches scenario.aircraft[i].
struct ReflyFlight {
  std::string flight_id;
  std::string icao_type;    ///< as recorded ("" unknown)
  std::string model_type;   ///< the catalogue's model type
  bool surrogate = false;
  std::string model;        ///< the catalogue's summary of the model
  Role role = Role::Arrival;
  StartKind start = StartKind::TmaEntry;
  double start_time_s = 0;  ///< UTC of the state it enters with (take-off: the first point)
  double mass_kg = 0;
  std::string recorded_runway;      ///< the runway end its track matches ("" none)
  traffic::Track recorded;          ///< the segment the fuel estimates run on
  double recorded_duration_s = 0;
};

/// A passage active in the window that is not flown, and why (never dropped silently).
struct SkippedPassage {
  std::string flight_id;
  std::string icao_type;
  std::string reason;
};

struct ReflyScenario {
  Scenario scenario;
  std::vector<ReflyFlight> flights;     ///< one per scenario aircraft, same order
  std::vector<SkippedPassage> skipped;
  Airport airport;                      ///< with the runways in use chosen
  std::string arrival_runway_why, departure_runway_why;
  RunwayUse runway_use;
  std::size_t passages_in_window = 0;   ///< flights + skipped
  int window_steps = 0;                 ///< steps from the window's start to its end
  double dt_s = 10;
  double from_s = 0;
  double to_s = 0;
};

/// The passages active in the window (traffic::WindowSelect::Active), in the input's order.
std::vector<const traffic::TmaPassage*> passages_in_window(const std::vector<traffic::TmaPassage>& passages,
                                                           double from_s, double to_s);

/// The scenario of a window. `model` gives the step (dt_s) and the landing envelope's radius.
/// Throws std::invalid_argument for an empty window or a runway the airport does not have.
ReflyScenario build_refly_scenario(const std::vector<traffic::TmaPassage>& passages, const Airport& airport,
                                   performance::PerformanceCatalog& catalog, const ModelSettings& model,
                                   const ReflySettings& settings);

/// The part of a track between two times, the ends interpolated when they fall between points.
traffic::Track cut_track(const traffic::Track& track, double from_s, double to_s);

/// The first time the track comes within `radius_m` of (x, y) horizontally (interpolated on
/// the segment that crosses), or nothing.
std::optional<double> first_time_within(const traffic::Track& track, double x_m, double y_m, double radius_m);

/// The first time the track is on final to `runway` inside the landing envelope's radius:
/// a point in front of the threshold within `radius_m`, within `cone_rad` of the approach
/// axis, its course within 30 deg of the landing heading; the time it crossed the radius
/// when the point before was outside it. Nothing when no point is.
std::optional<double> first_time_on_final(const traffic::Track& track, const Runway& runway, double radius_m,
                                          double cone_rad);

} // namespace tma::refly
