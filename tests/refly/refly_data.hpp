#pragma once
/// @file refly_data.hpp
/// @brief The shared SFO day read once per test binary, in the frame of config/airports/ksfo.yaml.
#include <string>

#include "adapters/config/airport_config.hpp"
#include "adapters/traffic/recorded_traffic.hpp"

namespace tma::refly::test {

inline std::string ksfo_airport_file() { return std::string(TMA_SOURCE_DIR) + "/config/airports/ksfo.yaml"; }
inline std::string sfo_data_dir() { return std::string(TMA_SHARED_DATA_DIR) + "/sfo-swim-2020-03-02"; }

inline const traffic::RecordedTraffic& sfo_day() {
  static const traffic::RecordedTraffic day = [] {
    traffic::DatasetSpec d;
    d.format = traffic::DatasetFormat::SfoSwim;
    d.path = sfo_data_dir();
    d.airport_icao = "KSFO";
    return traffic::load_recorded_traffic(d, config::load_airport_config(ksfo_airport_file()), traffic::CleaningSettings{});
  }();
  return day;
}

} // namespace tma::refly::test
