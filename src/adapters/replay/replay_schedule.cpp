#include "replay_schedule.hpp"

#include <map>

namespace tma::replay {

std::vector<ReplayFrame> schedule_replay(const std::vector<ReplayFlight>& flights) {
  // Times are compared exactly: at interval sampling every flight's ticks are the same exact
  // multiples of the interval (traffic::resample), so they meet in one frame.
  std::map<double, ReplayFrame> frames;
  for (std::size_t f = 0; f < flights.size(); ++f) {
    const std::vector<ReplaySample>& samples = flights[f].samples;
    for (std::size_t s = 0; s < samples.size(); ++s) frames[samples[s].time_s].samples.push_back({f, s});
    if (!samples.empty()) frames[flights[f].gone_at_s].gone.push_back(f);
  }
  std::vector<ReplayFrame> out;
  out.reserve(frames.size());
  for (auto& [time_s, frame] : frames) {
    frame.time_s = time_s;
    out.push_back(std::move(frame));
  }
  return out;
}

std::chrono::nanoseconds wall_offset(double time_s, double start_s, double rate) {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::duration<double>((time_s - start_s) / rate));
}

} // namespace tma::replay
