#include "playback_feed.hpp"

#include <spdlog/spdlog.h>

#include <chrono>

#include "adapters/config/scenario_config.hpp"
#include "adapters/config/solver_config.hpp"
#include "adapters/display/display_json.hpp"
#include "adapters/display/playback.hpp"
#include "adapters/performance/performance_catalog.hpp"

namespace tma::display {

PlaybackRun load_playback_run(const DisplayOptions& o) {
  // Types only set entry heights and masses, which the display does not use: the built-in
  // catalogue will do (as tma-plot reads scenarios).
  performance::PerformanceCatalog types;
  auto resolve = [&](const std::string& t) { return types.resolve(t).index; };
  auto lookup = [&](int i) -> const PerformanceParams& { return types.table().at(static_cast<std::size_t>(i)); };
  const config::ScenarioConfig sc = config::load_scenario_config(o.scenario, ModelSettings{}, resolve, lookup);
  const std::string solver_path = !o.solver.empty() ? o.solver : sc.solver_path;
  const config::SolverConfig solver = solver_path.empty() ? config::SolverConfig{} : config::load_solver_config(solver_path);

  PlaybackSettings ps;
  ps.minima = solver.model.separation;
  ps.horizon_steps = solver.model.horizon;
  output::RunResults results;
  const std::vector<DisplayFrame> frames = load_playback(o.play_dir, ps, &results);

  PlaybackRun run;
  run.step_s = results.info.dt_s > 0 ? results.info.dt_s : solver.model.dt_s;
  SceneInfo info{sc.scenario.name + " (playback of " + o.play_dir + ")", "playback", run.step_s, o.rate.value_or(1.0)};
  run.scene_json = scene_json(sc.airport, solver.model, info).dump();
  for (const DisplayFrame& f : frames) run.frame_json.push_back(frame_json(f).dump());
  spdlog::info("playback: {} steps of {} from {}, {} s a step at {}x", frames.size(), sc.scenario.name, o.play_dir,
               run.step_s, o.rate.value_or(1.0));
  return run;
}

void play(const PlaybackRun& run, const DisplayOptions& o, EventHub& hub, service::StopSignal& stop) {
  using Clock = std::chrono::steady_clock;
  const double period_s = run.step_s / o.rate.value_or(1.0);
  const auto period = std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(period_s));
  do {
    auto next = Clock::now();
    for (const std::string& f : run.frame_json) {
      if (stop.wait_until(next)) return;
      hub.publish("frame", f);
      next += period;  // from the schedule, not from now: no drift over a long run
    }
    if (stop.wait_until(next)) return;
  } while (o.loop);
  hub.publish("end", "{}");  // the page says the playback finished, not that a service is gone
  spdlog::info("playback: last step shown; still serving (Ctrl-C to stop)");
}

} // namespace tma::display
