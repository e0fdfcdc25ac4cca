/// tma-display: the controller display (issue 19). Serves one web page on a local port and
/// pushes every update to any number of browsers as Server-Sent Events: the traffic, the
/// advisories with their predicted tracks and the service's health, live from the DDS
/// topics or played back from a finished tma-sim run (--play).
#include <spdlog/spdlog.h>

#include <csignal>
#include <iostream>

#include "adapters/display/display_server.hpp"
#include "display_options.hpp"
#include "live_feed.hpp"
#include "playback_feed.hpp"
#include "service/signal_watch.hpp"
#include "web_assets.hpp"

int main(int argc, char** argv) {
  using namespace tma;
  // Before any thread: the server's and DDS's threads inherit the blocked signals.
  service::StopSignal stop;
  service::SignalWatch signals([&stop](int sig) {
    spdlog::info("{} received: stopping", sig == SIGINT ? "SIGINT" : "SIGTERM");
    stop.request();
  });

  display::DisplayOptions o;
  if (const auto code = display::parse_display_options(argc, argv, o)) return *code;
  try {
    display::EventHub hub;
    std::optional<display::PlaybackRun> run;
    if (o.playback()) run = display::load_playback_run(o);  // file errors before the port opens
    display::DisplayServer server(o.server, display::web::assets(), hub);
    server.start();
    // The one line a script waits for: where to point the browser.
    std::cout << "tma-display: serving http://" << o.server.host << ":" << server.port() << "/" << std::endl;
    if (run) {
      hub.set_scene(run->scene_json);  // a browser that comes first gets the airport at once
      while (o.wait_for_browser && server.open_streams() == 0 &&
             !stop.wait_until(std::chrono::steady_clock::now() + std::chrono::milliseconds(50))) {
      }
      display::play(*run, o, hub, stop);
      while (!stop.wait_until(std::chrono::steady_clock::now() + std::chrono::hours(1))) {
      }
    } else {
      display::run_live(o, hub, stop);
    }
    server.stop();
  } catch (const std::exception& e) {
    std::cerr << "tma-display: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
