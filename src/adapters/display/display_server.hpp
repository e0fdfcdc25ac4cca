#pragma once
/// @file display_server.hpp
/// @brief The display's HTTP side (cpp-httplib): the page's files, embedded in the binary,
/// at fixed paths, and `/events`, a Server-Sent Events stream of the hub's messages (the
/// frames from before the browser came as "backlog" events, then each new one). Any
/// other path is 404 (so no path reaches the file system: there is no file system behind
/// it), any method but GET/HEAD 405, a request line or header over the limits 4xx, a body
/// 413; the server keeps serving. Loopback unless told otherwise.
#include <atomic>
#include <cstddef>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "event_hub.hpp"

namespace httplib {
class Server;
}

namespace tma::display {

/// One file of the page, served at `path` (e.g. "/display.js"; "/" for the page itself).
struct WebAsset {
  std::string path;
  std::string content_type;
  std::string body;
};

struct ServerSettings {
  std::string host = "127.0.0.1";  ///< loopback: a display is for this machine unless told
  int port = 8090;                 ///< 0: any free port (tests), see DisplayServer::port()
  /// Event streams open at once; one more gets 503. Each holds one of the server's threads.
  int max_streams = 32;
  /// How often an idle stream sends an SSE comment: finds closed browsers, keeps proxies open.
  int keepalive_ms = 1000;
  std::size_t max_body_bytes = 1024;  ///< the page sends no bodies
  int io_timeout_s = 5;               ///< read/write timeout per request (slow-loris)
};

/// Parses "ADDR:PORT" (e.g. "127.0.0.1:8090", "0.0.0.0:80"); throws std::invalid_argument
/// naming the text and the allowed form.
void parse_listen(const std::string& text, ServerSettings& settings);

class DisplayServer {
 public:
  DisplayServer(ServerSettings settings, std::vector<WebAsset> assets, EventHub& hub);
  /// Stops (closes the hub's streams first).
  ~DisplayServer();
  DisplayServer(const DisplayServer&) = delete;
  DisplayServer& operator=(const DisplayServer&) = delete;

  /// Binds and starts serving on a thread of its own; throws std::runtime_error naming the
  /// address when it cannot bind.
  void start();
  void stop();
  /// The bound port (the chosen one when settings.port was 0).
  int port() const { return port_; }
  int open_streams() const { return open_streams_.load(); }

 private:
  void add_routes();

  ServerSettings settings_;
  std::vector<WebAsset> assets_;
  EventHub& hub_;
  std::unique_ptr<httplib::Server> server_;
  std::thread thread_;
  int port_ = 0;
  std::atomic<int> open_streams_{0};
};

} // namespace tma::display
