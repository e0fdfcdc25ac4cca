#include "event_hub.hpp"

namespace tma::display {

EventHub::EventHub(std::size_t ring_size, std::size_t replay_to_new)
    : ring_size_(ring_size < 1 ? 1 : ring_size), replay_to_new_(replay_to_new < ring_size ? replay_to_new : ring_size) {}

void EventHub::set_scene(std::string json) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    scene_ = std::move(json);
    ++scene_version_;
  }
  changed_.notify_all();
}

void EventHub::publish(std::string name, std::string json) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    ring_.push_back({next_seq_++, std::move(name), std::move(json)});
    while (ring_.size() > ring_size_) ring_.pop_front();
  }
  changed_.notify_all();
}

void EventHub::close() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    closed_ = true;
  }
  changed_.notify_all();
}

std::uint64_t EventHub::start_seq() const {
  std::lock_guard<std::mutex> lock(mutex_);
  const std::uint64_t last = next_seq_ - 1;
  return last > replay_to_new_ ? last - replay_to_new_ : 0;
}

std::uint64_t EventHub::published() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return next_seq_ - 1;
}

EventBatch EventHub::wait(std::uint64_t& after_seq, std::uint64_t& scene_version, std::chrono::milliseconds timeout) {
  std::unique_lock<std::mutex> lock(mutex_);
  auto ready = [&] { return closed_ || next_seq_ - 1 > after_seq || scene_version_ != scene_version; };
  changed_.wait_for(lock, timeout, ready);
  EventBatch batch;
  if (closed_) {
    batch.closed = true;
    return batch;
  }
  if (scene_version_ != scene_version && !scene_.empty()) {
    batch.events.push_back({0, "scene", scene_});
    scene_version = scene_version_;
  }
  if (!ring_.empty() && ring_.front().seq > after_seq + 1) batch.skipped = ring_.front().seq - after_seq - 1;
  for (const Event& e : ring_) {
    if (e.seq > after_seq) batch.events.push_back(e);
  }
  after_seq = next_seq_ - 1;
  return batch;
}

std::string sse_text(const Event& e) { return "event: " + e.name + "\ndata: " + e.data + "\n\n"; }

} // namespace tma::display
