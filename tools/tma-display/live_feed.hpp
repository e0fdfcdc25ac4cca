#pragma once
/// @file live_feed.hpp
/// @brief Live mode: subscribes to the service's topics (states, advisories, status; names,
/// QoS file and domain from its YAML) and publishes a frame to the hub after every status
/// (one per service update), and, while no status comes (the service is gone), one per
/// update interval from the states alone, so the traffic keeps moving on the page.
#include "adapters/display/event_hub.hpp"
#include "display_options.hpp"
#include "service/stop_signal.hpp"

namespace tma::display {

/// Runs until a stop request; throws std::runtime_error (or config::ConfigError) on a bad
/// service file or a DDS entity that cannot be created.
void run_live(const DisplayOptions& o, EventHub& hub, service::StopSignal& stop);

} // namespace tma::display
