#pragma once
/// @file model_probe.hpp
/// @brief Evaluates the host-device model functions on the GPU for arrays of inputs, so a
/// test can compare each with the same function on the CPU. No CUDA types here.
#include <string>
#include <vector>

#include "core/aircraft_state.hpp"
#include "core/model_settings.hpp"
#include "core/performance_params.hpp"
#include "core/runway_frame.hpp"

namespace tma::gpu_test {

struct ProbeInput {
  AircraftState state;
  Control control;
  Wind wind;
  real desired_bearing_rad;
};

/// Every output of one input; the CPU fills the same struct with the same functions.
struct ProbeOutput {
  AircraftState next;
  real thrust_idle_n, thrust_max_n, drag_n, fuel_kgps;
  real flow_heading, flow_distance_m;
  real heading_score, descent_score, bearing_score, speed_score, altitude_score;
  int landed;
  unsigned envelope;
};

/// The CPU reference.
ProbeOutput probe_host(const PerformanceParams& p, const ModelSettings& m, const RunwayFrame& f, const ProbeInput& in);

/// The same on the device; returns false with `why` on a CUDA error.
bool probe_device(const PerformanceParams& p, const ModelSettings& m, const RunwayFrame& f,
                  const std::vector<ProbeInput>& in, std::vector<ProbeOutput>& out, std::string& why);

} // namespace tma::gpu_test
