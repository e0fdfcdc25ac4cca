#include "playback.hpp"

#include <cmath>
#include <filesystem>
#include <map>

#include "conflict_pairs.hpp"

namespace tma::display {

namespace {

struct Known {
  std::string type;
  Role role = Role::Arrival;
};

/// The last row seen of each aircraft, for its ground speed and vertical rate.
struct Previous {
  double time_s = 0;
  AircraftState state;
};

DisplayAircraft aircraft_at(const TrajectoryRow& r, const Known& k, const Previous* before, const PlaybackSettings& s,
                            double dt_s) {
  DisplayAircraft a;
  a.id = r.id;
  a.callsign = r.id;
  a.type = k.type;
  a.role = k.role;
  a.state = r.state;
  a.infeasible_plan = r.infeasible_plan;
  a.ground_speed_mps = r.state.tas_mps;
  if (before && r.time_s > before->time_s) {
    const double span_s = r.time_s - before->time_s;
    a.ground_speed_mps = std::hypot(r.state.x_m - before->state.x_m, r.state.y_m - before->state.y_m) / span_s;
    a.vertical_rate_mps = (r.state.z_m - before->state.z_m) / span_s;
  }
  a.predicted = dead_reckon(r.state, a.vertical_rate_mps, r.time_s, dt_s, s.horizon_steps);
  a.dead_reckoned = true;
  return a;
}

}  // namespace

std::vector<DisplayFrame> playback_frames(const output::RunResults& results, const std::vector<TrajectoryRow>& rows,
                                          const PlaybackSettings& settings) {
  std::map<std::string, Known> known;
  for (const AircraftResult& a : results.result.aircraft) known[a.id] = {a.type, a.role};
  const double dt_s = results.info.dt_s > 0 ? results.info.dt_s : 10.0;

  std::map<int, std::vector<const TrajectoryRow*>> by_step;  // ordered: frames in step order
  for (const TrajectoryRow& r : rows) by_step[r.step].push_back(&r);

  std::map<std::string, Previous> previous;
  std::vector<DisplayFrame> frames;
  for (const auto& [step, step_rows] : by_step) {
    DisplayFrame f;
    f.update = static_cast<std::uint32_t>(step);
    f.time_s = step_rows.front()->time_s;
    DisplayStatus st;
    st.update = f.update;
    st.backend = results.info.backend;
    st.solve_ms = -1;  // a run keeps its mean and max solve time only (results.json totals)
    for (const TrajectoryRow* r : step_rows) {
      const auto k = known.find(r->id);
      const auto p = previous.find(r->id);
      f.aircraft.push_back(aircraft_at(*r, k != known.end() ? k->second : Known{"?", Role::Arrival},
                                       p != previous.end() ? &p->second : nullptr, settings, dt_s));
      previous[r->id] = {r->time_s, r->state};
      if (r->infeasible_plan) ++st.infeasible_aircraft;
    }
    st.active_aircraft = static_cast<int>(f.aircraft.size());
    st.updates_seen = static_cast<std::uint32_t>(frames.size() + 1);
    f.conflicts = find_conflicts(f.aircraft, settings.minima);
    st.predicted_conflicts = static_cast<int>(f.conflicts.size());
    f.status = st;
    frames.push_back(std::move(f));
  }
  return frames;
}

std::vector<DisplayFrame> load_playback(const std::string& run_dir, const PlaybackSettings& settings,
                                        output::RunResults* results_out) {
  const std::filesystem::path dir(run_dir);
  output::RunResults results = output::read_results_json((dir / "results.json").string());
  const std::vector<TrajectoryRow> rows = output::read_trajectory_csv((dir / "trajectory.csv").string());
  std::vector<DisplayFrame> frames = playback_frames(results, rows, settings);
  if (results_out) *results_out = std::move(results);
  return frames;
}

} // namespace tma::display
