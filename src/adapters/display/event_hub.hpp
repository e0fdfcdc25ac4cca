#pragma once
/// @file event_hub.hpp
/// @brief Fans the display's messages out to any number of browsers. One shared ring of the
/// latest messages, each with a sequence number; every browser's stream remembers the last
/// number it sent and waits for newer ones. A browser that falls behind the ring skips to
/// its oldest message (counted), so a slow browser never holds up the source or the others.
/// The scene (airport geometry) is kept apart and sent first on every new stream.
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <mutex>
#include <string>
#include <vector>

namespace tma::display {

/// One Server-Sent Event.
struct Event {
  std::uint64_t seq = 0;
  std::string name;  ///< SSE "event:" field: scene | frame
  std::string data;  ///< JSON, one line
};

/// What a stream's wait returns.
struct EventBatch {
  std::vector<Event> events;
  std::uint64_t skipped = 0;  ///< messages that fell out of the ring before this stream sent them
  bool closed = false;        ///< the hub is shutting down: end the stream
};

class EventHub {
 public:
  /// `ring_size`: messages kept; `replay_to_new`: how many of the latest a new browser gets
  /// at once (its trails start filled instead of empty).
  explicit EventHub(std::size_t ring_size = 256, std::size_t replay_to_new = 30);

  /// Replaces the scene; streams send it again (the source changed airport).
  void set_scene(std::string json);
  void publish(std::string name, std::string json);
  /// Wakes every stream and makes it end.
  void close();

  /// Where a new stream starts: its first wait returns the scene and the latest
  /// `replay_to_new` messages.
  std::uint64_t start_seq() const;
  /// Messages after `after_seq` (and the scene when it changed since `scene_version`),
  /// waiting at most `timeout` for one; updates both.
  EventBatch wait(std::uint64_t& after_seq, std::uint64_t& scene_version, std::chrono::milliseconds timeout);

  std::uint64_t published() const;

 private:
  mutable std::mutex mutex_;
  std::condition_variable changed_;
  std::deque<Event> ring_;
  std::size_t ring_size_;
  std::size_t replay_to_new_;
  std::uint64_t next_seq_ = 1;
  std::string scene_;
  std::uint64_t scene_version_ = 0;
  bool closed_ = false;
};

/// The SSE wire form of one event: "event: NAME\ndata: JSON\n\n" (the JSON has no newline).
std::string sse_text(const Event& e);

} // namespace tma::display
