#pragma once
/// @file display_json.hpp
/// @brief The display's messages to the page, as JSON: a "scene" with the airport's
/// geometry (sent first to every browser) and a "frame" per update. Positions stay in local
/// metres (the page draws the plan view in them); everything a controller reads is turned
/// into feet, knots, feet per minute and compass degrees here, at the edge (ARCHITECTURE 8).
#include <string>

#include <nlohmann/json.hpp>

#include "core/airport.hpp"
#include "core/model_settings.hpp"
#include "display_frame.hpp"

namespace tma::display {

/// What the page is told about where the data comes from.
struct SceneInfo {
  std::string title;   ///< e.g. the scenario's or the service's name
  std::string source;  ///< "playback" | "live"
  double interval_s = 10;  ///< update interval, source clock
  double rate = 1;         ///< the source's clock runs this many times faster than real time
};

/// TMA boundary (circle), runways (threshold and far end), the arrival runway's landing
/// envelope outline (SPEC E6 sector), the guidance's join point (intercept field only) and
/// the separation minima the conflict lines use.
nlohmann::json scene_json(const Airport& airport, const ModelSettings& model, const SceneInfo& info);

nlohmann::json frame_json(const DisplayFrame& frame);

} // namespace tma::display
