#include "track_builder.hpp"

#include <algorithm>

namespace tma::traffic {

Track& TrackBuilder::track(const std::string& flight_id, const std::string& source) {
  const auto [it, inserted] = index_.try_emplace(flight_id, tracks_.size());
  if (inserted) {
    Track t;
    t.flight_id = flight_id;
    t.source = source;
    tracks_.push_back(std::move(t));
  }
  return tracks_[it->second];
}

std::vector<Track> TrackBuilder::finish(double split_gap_s) && {
  if (split_gap_s <= 0) return std::move(tracks_);
  std::vector<Track> out;
  for (Track& t : tracks_) {
    std::stable_sort(t.points.begin(), t.points.end(),
                     [](const TrackPoint& a, const TrackPoint& b) { return a.time_s < b.time_s; });
    Track piece = t;
    piece.points.clear();
    int part = 1;
    for (std::size_t i = 0; i < t.points.size(); ++i) {
      if (i > 0 && t.points[i].time_s - t.points[i - 1].time_s > split_gap_s) {
        out.push_back(piece);
        piece.points.clear();
        piece.flight_id = t.flight_id + "#" + std::to_string(++part);
      }
      piece.points.push_back(t.points[i]);
    }
    out.push_back(std::move(piece));
  }
  return out;
}

} // namespace tma::traffic
