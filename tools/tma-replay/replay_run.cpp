#include "replay_run.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <chrono>
#include <set>

#include "adapters/dds/incompatible_readers.hpp"
#include "state_message.hpp"

namespace tma::tools {

using namespace std::chrono;

namespace {

/// Acknowledgement waits between frames are cut into slices this long, so a stop request is
/// seen promptly even when a subscriber is slow.
constexpr milliseconds kAckSlice{50};

}  // namespace

replay::PublishCounts run_replay(const replay::ReplayPlan& plan, const std::vector<replay::ReplayFrame>& frames,
                                 const RunClock& clock, ReplayFeed& feed, service::StopSignal& stop,
                                 ProgressBar& progress) {
  replay::PublishCounts c;
  std::set<std::size_t> live;  // flights with a sample written and not yet disposed
  std::set<std::size_t> started;
  std::set<std::size_t> warned;
  std::uint32_t incompatible_seen = 0;
  auto dispose = [&](std::size_t f) {
    const dds::WriteResult w = feed.states().dispose(plan.flights[f].id);
    if (!w.ok) spdlog::warn("flight {}: not disposed: {}", plan.flights[f].id, w.error);
    else ++c.disposed;
    live.erase(f);
  };
  const steady_clock::time_point t0 = steady_clock::now();
  for (std::size_t i = 0; i < frames.size(); ++i) {
    const replay::ReplayFrame& frame = frames[i];
    if (stop.wait_until(t0 + replay::wall_offset(frame.time_s, clock.start_s, clock.rate))) {
      c.stopped = true;
      break;
    }
    for (const replay::SampleRef& r : frame.samples) {
      const replay::ReplayFlight& f = plan.flights[r.flight];
      const dds::WriteResult w = feed.states().write(state_message(f, f.samples[r.sample]));
      if (!w.ok) {
        // Counted and logged once per flight; the flight's other samples still go out.
        ++c.failed;
        if (warned.insert(r.flight).second) spdlog::warn("flight {}: sample refused: {}", f.id, w.error);
        continue;
      }
      ++c.samples;
      live.insert(r.flight);
      started.insert(r.flight);
    }
    for (const std::size_t f : frame.gone) {
      if (live.count(f)) dispose(f);
    }
    const std::string news =
        dds::incompatible_readers_news(feed.states().offered_incompatible_qos(), incompatible_seen, "states writer");
    if (!news.empty()) spdlog::warn("{}", news);
    if (c.frames++ == 0) c.first_time_s = frame.time_s;
    c.last_time_s = frame.time_s;
    progress.update(frame.time_s, live.size(), c.samples);
    // Until the next frame is due, let every subscriber acknowledge this one: the writer keeps
    // one sample per aircraft, so a sample still unacknowledged when the next is written would
    // be replaced, not repaired. A slow subscriber only delays this wait, never the schedule.
    if (i + 1 < frames.size()) {
      const steady_clock::time_point next = t0 + replay::wall_offset(frames[i + 1].time_s, clock.start_s, clock.rate);
      while (!stop.requested() && steady_clock::now() < next &&
             !feed.states().wait_for_acknowledgments(std::min<nanoseconds>(next - steady_clock::now(), kAckSlice))) {
      }
    }
  }
  progress.update(c.last_time_s, live.size(), c.samples, true);
  progress.finish();
  const std::set<std::size_t> remaining = live;
  for (const std::size_t f : remaining) dispose(f);
  feed.states().flush_last_samples();
  c.flights_started = started.size();
  c.wall_s = duration<double>(steady_clock::now() - t0).count();
  return c;
}

} // namespace tma::tools
