#pragma once
/// @file measured_track.hpp
/// @brief A measured flight as the fuel estimates' recorded track: positions by dead
/// reckoning of the 1 Hz ground velocity (the recorders log no position), then sampled every
/// interval as a surveillance feed would (the report's 60 s FlightRadar24 minutes), and the
/// measured burn over exactly the span of those samples.
#include <cstddef>
#include <vector>

#include "core/recorded_sample.hpp"
#include "measured_flight.hpp"

namespace tma::traffic {

/// The records [begin, end) every interval_s (the first record at or after each multiple of
/// interval_s from records[begin]), as recorded samples: x, y from the ground velocity
/// integrated at the records' own rate (trapezoid); z the pressure altitude (the model's
/// ISA height); TAS; chi the air heading. A recorder without track or heading (the QAR)
/// is laid along +x with heading = track = east: its wind then is the along-track wind only.
/// interval_s <= 0 takes every record.
std::vector<RecordedSample> measured_track(const MeasuredFlight& flight, std::size_t begin, std::size_t end,
                                           double interval_s);

/// Measured fuel (kg) between two times: the records' flow times their interval, for the
/// records with time in [from_s, to_s).
double measured_fuel_kg(const MeasuredFlight& flight, double from_s, double to_s);

} // namespace tma::traffic
