#include "plant_run.hpp"

#include <spdlog/fmt/fmt.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <random>
#include <stdexcept>

#include "adapters/dds/incompatible_readers.hpp"
#include "adapters/geodesy/local_frame.hpp"
#include "advisory_inbox.hpp"
#include "core/plant.hpp"
#include "plant_link.hpp"
#include "service/update_clock.hpp"

namespace tma::plant {

namespace {

using namespace std::chrono;

/// A flying aircraft's state as a source publishes it.
dds::StateMessage state_message(const ScenarioAircraft& a, const AircraftState& s, double time_s, real climb_rad,
                                const geodesy::LocalFrame& frame) {
  dds::StateMessage m;
  m.id = a.id;
  m.callsign = a.id;
  m.icao_type = a.type;
  m.role = a.role;
  m.role_code = static_cast<int>(a.role);
  m.time_s = time_s;
  const geodesy::Geodetic g = frame.from_model(geodesy::LocalPoint{s.x_m, s.y_m, s.z_m});
  m.lat_deg = g.lat_deg;
  m.lon_deg = g.lon_deg;
  m.altitude_msl_m = g.height_m;
  m.state = s;
  m.vertical_rate_mps = s.tas_mps * std::sin(climb_rad);
  // The controller's targets travel as flight-plan intent, verbatim (tma-sim passes the
  // scenario's values for every role).
  m.intent.desired_bearing_rad = a.desired_bearing_rad;
  m.intent.target_alt_m = a.target_alt_m;
  m.intent.target_tas_mps = a.target_tas_mps;
  if (a.role == Role::Arrival) m.intent = dds::no_intent();  // departure-only fields
  m.emergency = a.emergency;
  m.source = dds::StateSource::Simulation;
  return m;
}

/// This run's identity in its frames: random, so that a service that outlives one run takes
/// the next run's frame 0 for a new run rather than for a repeat of the last run's.
std::uint64_t draw_run_id() {
  std::random_device device;
  return (static_cast<std::uint64_t>(device()) << 32) | device();
}

std::string step_line(int step, int active, int losses, int unadvised, const std::optional<dds::StatusMessage>& s) {
  std::string line = fmt::format("step {:4d}  active {:2d}  losses {}  unadvised {}", step, active, losses, unadvised);
  if (!s) return line + "  | no service status yet";
  return line + fmt::format("  | update {:4d}  solve {:7.1f} ms  iter {:3d}  deadline {}  conflicts {}  fallbacks {}",
                            s->update, s->solve_ms, s->iterations, s->deadline_met ? "met   " : "MISSED",
                            s->predicted_conflicts, s->fallback_advisories);
}

}  // namespace

void write_advisories_csv(const std::string& path, const std::vector<FlownAdvisory>& advisories) {
  std::ofstream f(path);
  if (!f) throw std::runtime_error("cannot write " + path);
  f << "step,time_s,id,update,heading_deg,altitude_ft,speed_kt,vertical_rate_fpm,fallback,no_feasible_plan,"
       "predicted_conflict\n";
  for (const FlownAdvisory& a : advisories) {
    f << fmt::format("{},{:.1f},{},{},{:.6f},{:.6f},{:.6f},{:.6f},{:d},{:d},{:d}\n", a.step, a.time_s, a.id, a.update,
                     a.terms.heading_deg, a.terms.altitude_ft, a.terms.speed_kt, a.terms.vertical_rate_fpm,
                     a.flags.fallback, a.flags.no_feasible_plan, a.flags.predicted_conflict);
  }
  if (!f) throw std::runtime_error("failed writing " + path);
}

PlantRunResult run_plant(const PlantSetup& setup, const PlantRunOptions& o, service::StopSignal& stop,
                         std::ostream& out) {
  PlantRunResult run;
  const double dt_s = setup.model.dt_s;
  const double wall_interval_s = dt_s / o.rate;
  AdvisoryInbox inbox;
  PlantLink link(o, o.lockstep ? std::nullopt : std::optional<double>(wall_interval_s), inbox);
  const geodesy::LocalFrame frame = geodesy::make_local_frame(setup.airport);
  spdlog::info("tma-plant: scenario {} ({} aircraft), {} on domain {} (network {}, DDS-Security {}), waiting for the service",
               setup.scenario.name, setup.scenario.aircraft.size(),
               o.lockstep ? "lockstep" : fmt::format("rate {}", o.rate), o.domain, o.network,
               o.security_dir.empty() ? std::string("off") : "on (" + o.security_dir + ", role source)");
  if (!link.wait_for_service(duration_cast<milliseconds>(duration<double>(o.wait_service_s)), o.lockstep,
                             o.wait_readers)) {
    spdlog::error("no advisory service (and {} reader(s) of the states) matched within {} s on domain {} (network {}: the service's dds.network and dds.security must be the same)",
                  o.wait_readers, o.wait_service_s, o.domain, o.network);
    run.service_found = false;
    return run;
  }

  Plant plant(setup.airport, setup.scenario, setup.model, setup.perf_table, setup.plant);
  const Scenario& sc = plant.scenario();
  std::vector<real> last_climb(sc.aircraft.size(), 0.0f);
  std::vector<bool> published(sc.aircraft.size(), false);
  const nanoseconds period = duration_cast<nanoseconds>(duration<double>(wall_interval_s));
  service::UpdateClock clock(period, steady_clock::now());
  const std::uint64_t run_id = draw_run_id();
  std::uint32_t incompatible_seen = 0;
  int step = 0;
  for (; step < sc.max_steps; ++step) {
    if (stop.requested()) {
      run.stopped = true;
      break;
    }
    if (!plant.begin_step(step)) break;
    const double time_s = step * dt_s;
    dds::FrameMessage f;
    f.source = "tma-plant";
    f.run = run_id;
    f.frame = static_cast<std::uint32_t>(step);
    f.time_s = time_s;
    for (std::size_t i : plant.flying()) {
      const dds::WriteResult w = link.states().write(state_message(sc.aircraft[i], plant.state(i), time_s, last_climb[i], frame));
      if (!w.ok) spdlog::error("state of {} not published: {}", sc.aircraft[i].id, w.error);
      published[i] = true;
      f.ids.push_back(sc.aircraft[i].id);
    }
    link.frames().write(f);
    const SteadyTime frame_sent = steady_clock::now();
    const std::string news =
        dds::incompatible_readers_news(link.states().offered_incompatible_qos(), incompatible_seen, "states writer");
    if (!news.empty()) spdlog::warn("{}", news);

    if (o.lockstep) {
      // The service solves this very frame; its advisories carry the frame's number.
      const SteadyTime until = steady_clock::now() + duration_cast<nanoseconds>(duration<double>(o.step_timeout_s));
      bool in_time = false;
      while (!stop.requested() && steady_clock::now() < until && !in_time) {
        in_time = inbox.wait_for_advisories(f.ids, f.frame, std::min(until, steady_clock::now() + milliseconds(50))) &&
                  inbox.wait_for_status(f.frame, until);
      }
      if (stop.requested()) {
        run.stopped = true;
        break;
      }
      if (!in_time) {
        // A lockstep run cannot go on without its service: stop here rather than hold.
        ++run.timeouts;
        spdlog::error("step {}: the advisories of update {} did not all arrive within {} s: stopping", step, f.frame,
                      o.step_timeout_s);
        break;
      }
      run.round_trip_ms.push_back(duration<double, std::milli>(steady_clock::now() - frame_sent).count());
    } else {
      // Fly the interval; advisories arrive meanwhile. Drift-free: step k+1 at start + (k+1) P.
      if (stop.wait_until(clock.at(static_cast<std::uint64_t>(step + 1)))) {
        run.stopped = true;
        break;
      }
    }

    std::vector<AppliedControl> controls;
    int unadvised = 0;
    for (std::size_t i : plant.flying()) {
      const std::optional<dds::AdvisoryMessage> a = inbox.latest(sc.aircraft[i].id);
      std::optional<Control> c;
      if (a && (!o.lockstep || a->update == f.frame)) c = control_at(*a, time_s);
      if (!c) ++unadvised;
      else run.advisories.push_back({step, time_s, sc.aircraft[i].id, a->update, a->terms, a->flags});
      controls.push_back(c ? AppliedControl{*c, a->flags.no_feasible_plan} : AppliedControl{plant_hold_control(), false});
      last_climb[i] = controls.back().control.climb_rad;
    }
    run.unadvised_steps += unadvised;
    const std::vector<std::size_t> flew = plant.flying();
    const int losses = plant.advance(controls);
    // Aircraft that landed or left: gone from the picture now, not after a staleness limit.
    for (std::size_t i : flew) {
      if (plant.result(i).outcome != Outcome::Flying && published[i]) {
        link.states().dispose(sc.aircraft[i].id);
        published[i] = false;
      }
    }
    if (!o.quiet) out << step_line(step, static_cast<int>(flew.size()), losses, unadvised, inbox.status()) << std::endl;
  }
  for (std::size_t i = 0; i < sc.aircraft.size(); ++i) {
    if (published[i]) link.states().dispose(sc.aircraft[i].id);
  }
  // The disposals must reach the service before this source leaves (a writer deleted with
  // samples unacknowledged drops them); else the service keeps the last aircraft, and the
  // states of a next run, earlier in time, are stale against them.
  if (!link.states().flush_last_samples()) {
    spdlog::warn("the service did not acknowledge the last disposals within {} s",
                 duration<double>(dds::Writer<dds::StateMessage>::kLastSamplesWait).count());
  }
  run.result = plant.finish(step);
  const ServiceStats st = inbox.stats();
  if (const std::optional<dds::StatusMessage> last = inbox.status()) run.service_backend = last->backend;
  // The summary's solve times are the service's, as its status reported them.
  run.result.mean_solve_ms = st.updates ? st.solve_ms_sum / st.updates : 0.0;
  run.result.max_solve_ms = st.solve_ms_max;
  out << fmt::format("service: {} updates seen, deadline met in {} ({:.1f} %), solve {:.1f} ms mean, {:.1f} ms max, "
                     "{} fallback advisories; {} aircraft-steps flown without an advisory\n",
                     st.updates, st.deadline_met, st.updates ? 100.0 * st.deadline_met / st.updates : 0.0,
                     st.updates ? st.solve_ms_sum / st.updates : 0.0, st.solve_ms_max, st.fallback_advisories,
                     run.unadvised_steps);
  if (!run.round_trip_ms.empty()) {
    std::vector<double> rt = run.round_trip_ms;
    std::sort(rt.begin(), rt.end());
    double sum = 0.0;
    for (double v : rt) sum += v;
    out << fmt::format("lockstep round trip (frame written to its advisories and status in): {} steps, "
                       "p50 {:.2f} ms, mean {:.2f} ms, max {:.2f} ms\n",
                       rt.size(), rt[rt.size() / 2], sum / static_cast<double>(rt.size()), rt.back());
  }
  return run;
}

} // namespace tma::plant
