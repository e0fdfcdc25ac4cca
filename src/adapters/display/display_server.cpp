#include "display_server.hpp"

#include <stdexcept>

#include <httplib.h>

namespace tma::display {

namespace {

/// Headers on every answer: the page loads only its own files (no inline script, nothing
/// from elsewhere), and nothing is cached (a rebuilt binary serves a new page).
void common_headers(httplib::Response& res) {
  res.set_header("Cache-Control", "no-store");
  res.set_header("X-Content-Type-Options", "nosniff");
  res.set_header("Content-Security-Policy", "default-src 'self'; img-src 'self' data:");
}

void error_page(httplib::Response& res, int status, const std::string& why) {
  res.status = status;
  res.set_content(std::to_string(status) + " " + why + "\n", "text/plain");
}

}  // namespace

void parse_listen(const std::string& text, ServerSettings& s) {
  const auto colon = text.rfind(':');
  const std::string form = "'" + text + "': --listen wants ADDR:PORT, e.g. 127.0.0.1:8090 (port 0 to 65535)";
  if (colon == std::string::npos || colon == 0 || colon + 1 == text.size()) throw std::invalid_argument(form);
  const std::string port_text = text.substr(colon + 1);
  if (port_text.find_first_not_of("0123456789") != std::string::npos || port_text.size() > 5) {
    throw std::invalid_argument(form);
  }
  const int port = std::stoi(port_text);
  if (port > 65535) throw std::invalid_argument(form);
  s.host = text.substr(0, colon);
  s.port = port;
}

DisplayServer::DisplayServer(ServerSettings settings, std::vector<WebAsset> assets, EventHub& hub)
    : settings_(std::move(settings)), assets_(std::move(assets)), hub_(hub), server_(std::make_unique<httplib::Server>()) {
  // Streams hold a thread each for as long as the browser watches: room for all of them
  // and a few ordinary requests besides (httplib's default pool is 8).
  const std::size_t threads = static_cast<std::size_t>(settings_.max_streams) + 8;
  server_->new_task_queue = [threads] { return new httplib::ThreadPool(threads); };
  server_->set_payload_max_length(settings_.max_body_bytes);
  server_->set_read_timeout(settings_.io_timeout_s, 0);
  server_->set_write_timeout(settings_.io_timeout_s, 0);
  // The request line and each header line are limited to 8 KiB inside httplib
  // (CPPHTTPLIB_REQUEST_URI_MAX_LENGTH: 414, CPPHTTPLIB_HEADER_MAX_LENGTH: 400); here the
  // number of headers, which httplib does not bound.
  server_->set_pre_routing_handler([](const httplib::Request& req, httplib::Response& res) {
    common_headers(res);
    constexpr std::size_t kMaxHeaders = 64;
    if (req.headers.size() > kMaxHeaders) {
      error_page(res, 431, "Request Header Fields Too Large");
      return httplib::Server::HandlerResponse::Handled;
    }
    if (req.method != "GET" && req.method != "HEAD") {
      error_page(res, 405, "Method Not Allowed");
      return httplib::Server::HandlerResponse::Handled;
    }
    return httplib::Server::HandlerResponse::Unhandled;
  });
  server_->set_error_handler([](const httplib::Request&, httplib::Response& res) {
    common_headers(res);
    if (res.body.empty()) {
      const char* why = res.status == 404 ? "Not Found" : "Bad Request";
      error_page(res, res.status, why);
    }
  });
  add_routes();
}

DisplayServer::~DisplayServer() { stop(); }

void DisplayServer::add_routes() {
  server_->Get("/events", [this](const httplib::Request&, httplib::Response& res) {
    if (open_streams_.fetch_add(1) >= settings_.max_streams) {
      open_streams_.fetch_sub(1);
      error_page(res, 503, "Too many event streams");
      return;
    }
    res.set_header("X-Accel-Buffering", "no");
    auto after_seq = std::make_shared<std::uint64_t>(hub_.start_seq());
    auto scene_version = std::make_shared<std::uint64_t>(0);
    // Frames published before this browser came are sent as "backlog" (its trails fill at
    // once), so the page can tell them from the updates it is to draw one by one.
    const std::uint64_t live_from = hub_.published();
    const auto keepalive = std::chrono::milliseconds(settings_.keepalive_ms);
    res.set_chunked_content_provider(
        "text/event-stream",
        [this, after_seq, scene_version, keepalive, live_from](std::size_t, httplib::DataSink& sink) {
          const EventBatch batch = hub_.wait(*after_seq, *scene_version, keepalive);
          if (batch.closed) {
            sink.done();
            return false;
          }
          std::string text;
          for (const Event& e : batch.events) {
            const bool backlog = e.name == "frame" && e.seq <= live_from;
            text += sse_text(backlog ? Event{e.seq, "backlog", e.data} : e);
          }
          if (text.empty()) text = ": keepalive\n\n";  // a closed browser shows up as a failed write
          return sink.write(text.data(), text.size());
        },
        [this](bool) { open_streams_.fetch_sub(1); });
  });
  // Everything else: the page's files by exact path. httplib's patterns are regular
  // expressions; one catch-all and a lookup keep "/../x", "/%2e%2e/x" and friends plain
  // misses (404) with no pattern to get wrong.
  server_->Get(".*", [this](const httplib::Request& req, httplib::Response& res) {
    for (const WebAsset& a : assets_) {
      if (req.path == a.path) {
        res.set_content(a.body, a.content_type.c_str());
        return;
      }
    }
    error_page(res, 404, "Not Found");
  });
}

void DisplayServer::start() {
  if (settings_.port == 0) {
    port_ = server_->bind_to_any_port(settings_.host);
  } else {
    port_ = server_->bind_to_port(settings_.host, settings_.port) ? settings_.port : -1;
  }
  if (port_ <= 0) {
    throw std::runtime_error("cannot listen on " + settings_.host + ":" + std::to_string(settings_.port) +
                             " (in use, or not an address of this machine)");
  }
  thread_ = std::thread([this] { server_->listen_after_bind(); });
}

void DisplayServer::stop() {
  hub_.close();
  if (server_) server_->stop();
  if (thread_.joinable()) thread_.join();
}

} // namespace tma::display
