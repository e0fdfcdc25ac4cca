#pragma once
/// @file advisory_builder.hpp
/// @brief Advisories from plans: a solved plan as the optimiser returned it, or a fallback
/// (a previous plan shifted to now, or "hold heading, altitude and speed" when there is none)
/// predicted forward with the model and the nominal wind. Adds thrust in newtons (SPEC C6)
/// and the controller's terms (heading, altitude, speed, vertical rate for the next interval).
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "adapters/dds/messages.hpp"
#include "core/mpc_controller.hpp"
#include "core/wind_field.hpp"
#include "traffic_picture.hpp"

namespace tma::service {

class AdvisoryBuilder {
 public:
  /// `arrival_runway_name`: the designator the landing sequence's slots carry.
  AdvisoryBuilder(const ModelSettings& model, std::vector<PerformanceParams> perf_table, RunwayFrame arrival_runway,
                  std::string arrival_runway_name, const WindSettings& wind);

  /// From this update's plan for the aircraft.
  dds::AdvisoryMessage solved(const Track& t, const AircraftPlan& plan, std::uint32_t update,
                              const UpdateResult& result) const;

  /// A flagged fallback flying `controls` (H of them) from the aircraft's current state.
  dds::AdvisoryMessage fallback(const Track& t, const std::vector<Control>& controls, dds::PlanSource source,
                                std::uint32_t update) const;

  /// H steps of "hold heading, altitude and speed": wings level, level flight, the throttle
  /// whose thrust balances drag at the current state (clipped to idle..max).
  std::vector<Control> hold(const Track& t) const;

  /// The aircraft `gap_s` after its sample, which is `gap_s` before update `update`'s time
  /// (common_instant.hpp), in the forecast wind of each step's time, flying `flown` (the controls of its advice from the sample's
  /// time on, one a step of the model's dt, the last repeated: PlanBook::flown_from), as an
  /// aircraft that follows its advice does; without advice, hold(), as a fallback is
  /// predicted.
  AircraftState dead_reckoned(const Track& t, double gap_s, std::uint32_t update,
                              const std::optional<std::vector<Control>>& flown = std::nullopt) const;


 private:
  dds::AdvisoryMessage common(const Track& t, std::uint32_t update) const;
  void fill_steps(dds::AdvisoryMessage& a, const Track& t, const std::vector<Control>& controls,
                  const std::vector<AircraftState>& predicted) const;
  const PerformanceParams& perf(const Track& t) const;

  ModelSettings model_;
  std::vector<PerformanceParams> perf_;
  RunwayFrame arrival_rwy_;
  std::string arrival_runway_name_;
  WindField wind_;  ///< only its nominal part: fallback predictions use the forecast
};

} // namespace tma::service
