#pragma once
/// @file recorded_traffic.hpp
/// @brief A recorded data set made ready for the TMA, the steps every tool takes in the same
/// order: the airport from OurAirports, the data set read, every track cleaned in the
/// airport's frame, and each clipped to the TMA circle.
#include <cstddef>
#include <filesystem>
#include <vector>

#include "cleaning_settings.hpp"
#include "core/airport.hpp"
#include "dataset.hpp"
#include "ourairports.hpp"
#include "tma_clip.hpp"

namespace tma::traffic {

struct RecordedTraffic {
  Airport airport;
  std::size_t flights_read = 0;   ///< tracks the reader returned
  std::size_t records = 0;        ///< point records the reader saw
  std::size_t flights_cleaned = 0;
  RejectionLog read_rejections;
  RejectionLog cleaning_rejections;
  /// Every flight that entered the TMA circle of `airport.tma_radius_m`, by entry time.
  std::vector<TmaPassage> passages;
};

/// Throws what the airport loader and the readers throw (std::runtime_error naming the file).
RecordedTraffic load_recorded_traffic(const DatasetSpec& dataset, const std::filesystem::path& runways_csv,
                                      const AirportOptions& airport, const CleaningSettings& cleaning);

/// The same with the airport given (e.g. from an airport file, config/airports/*.yaml): the
/// tracks are localised in its frame (reference point and elevation) and clipped to its
/// `tma_radius_m`. Throws what the readers throw.
RecordedTraffic load_recorded_traffic(const DatasetSpec& dataset, const Airport& airport,
                                      const CleaningSettings& cleaning);

} // namespace tma::traffic
