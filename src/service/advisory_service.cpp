#include "advisory_service.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <cmath>
#include <iterator>
#include <set>

#include "backend_factory.hpp"
#include "common_instant.hpp"
#include "conflict_probe.hpp"
#include "log_text.hpp"
#include "priority.hpp"
#include "update_clock.hpp"
#include "core/model_settings.hpp"

namespace tma::service {

namespace {

using namespace std::chrono;

/// Waits in slices so a stop request is seen within one slice.
constexpr milliseconds kStopSlice{50};

nanoseconds to_wall(double seconds_model, double rate) {
  return duration_cast<nanoseconds>(duration<double>(seconds_model / rate));
}

}  // namespace

AdvisoryService::AdvisoryService(ServiceConfig config, ServiceOptions options, StopSignal& stop,
                                 UpdateObserver on_update)
    : config_(std::move(config)), options_(options), stop_(stop), on_update_(std::move(on_update)),
      types_(config_.openap_dir) {
  const ModelSettings& model = config_.solver.model;
  if (model.horizon > kMaxHorizon) throw std::runtime_error("mpc.horizon above the supported " + std::to_string(kMaxHorizon));
  departure_runway_chi_rad_ = config_.airport.runway(config_.airport.departure_runway).landing_chi_rad;
  const RunwayFrame arrival_rwy = config_.airport.runway(config_.airport.arrival_runway).frame();
  auto controller = std::make_unique<MpcController>(model, config_.solver.smc, types_.table(), arrival_rwy, config_.wind,
                                                    make_backend(config_.solver));
  controller->set_sequencing(config_.solver.sequencing);
  worker_ = std::make_unique<SolveWorker>(std::move(controller));
  builder_ = std::make_unique<AdvisoryBuilder>(model, types_.table(), arrival_rwy, config_.airport.arrival_runway,
                                               config_.wind);

  PictureSettings picture = config_.picture;
  picture.hold_for_restart = config_.clock.mode == ClockMode::Lockstep;  // for restart_run
  picture.rate = config_.clock.rate;  // after any --rate override
  picture_ = std::make_unique<TrafficPicture>(
      picture, [this](const std::string& t) { return types_.resolve(t); },
      [](const std::string& id, RejectReason r, const std::string& detail) {
        spdlog::warn("aircraft {}: sample rejected ({}): {} [logged once per aircraft and reason]", log_text(id),
                     reject_reason_name(r), detail);
      },
      [](const std::string& id, const std::string& type, const TypeInfo& info) {
        spdlog::warn("aircraft {}: type '{}' has no performance data, advised on a surrogate ({}): {}", log_text(id),
                     log_text(type), info.model_type, info.reason);
      },
      [](const std::string& source, const std::string& why) {
        spdlog::warn("source {}: over its limit ({}): its new ids are rejected and its aircraft not advised "
                     "[logged once per source]", source, why);
      });

  const bool realtime = config_.clock.mode == ClockMode::Realtime;
  const double wall_interval_s = config_.wall_interval_s();
  dds::DomainSettings ds;
  ds.domain_id = config_.dds.domain;
  ds.qos_file = config_.dds.qos_file;
  ds.participant_profile = dds::participant_profile_for_network(config_.dds.network);
  ds.participant_name = config_.name;
  if (config_.dds.security.enabled) ds.security = dds::security_files(config_.dds.security.dir, "service");
  domain_ = std::make_unique<dds::Domain>(ds);
  // Deadlines follow the (scaled) update interval in real time; a lockstep run is paced by
  // its source, so no deadline applies. Readers ask for 1.5 intervals: jitter is no miss.
  const std::optional<double> offered = realtime ? std::optional<double>(wall_interval_s) : std::nullopt;
  const std::optional<double> requested = realtime ? std::optional<double>(1.5 * wall_interval_s) : std::nullopt;
  advisories_ = std::make_unique<dds::Writer<dds::AdvisoryMessage>>(
      *domain_, config_.dds.topics.advisories, dds::EndpointQos{"tma_advisories_writer", offered});
  status_ = std::make_unique<dds::Writer<dds::StatusMessage>>(*domain_, config_.dds.topics.status,
                                                               dds::EndpointQos{"tma_status_writer", offered});
  dds::ReaderHandlers<dds::StateMessage> sh;
  sh.on_sample = [this](dds::StateMessage&& m) { picture_->offer(m, steady_clock::now()); };
  sh.on_disposed = [this](const std::string& id) { picture_->remove(id); };
  sh.on_liveliness = [](int alive) { spdlog::info("state sources alive: {}", alive); };
  sh.on_refused = [this](std::uint32_t refused, std::uint32_t lost, const std::string& what) {
    dds_refused_ = refused;
    dds_lost_ = lost;
    // Logged when it first happens and at each recreation of the reader, not per sample.
    if (what.rfind("reader", 0) == 0 || !warned_refused_.exchange(true)) {
      spdlog::warn("states reader: {} ({} samples refused, {} lost so far)", what, refused, lost);
    }
  };
  // A source whose QoS cannot match is otherwise silent on both sides: logged once per such
  // writer, with what this reader requests, and counted in the status. One that offers
  // RELIABLE and XCDR1 is heard all the same by the lenient reader (logged below).
  sh.on_incompatible_qos = [this, requested](std::uint32_t total, const std::string& policy) {
    incompatible_writers_ = total;
    spdlog::warn("states reader: a state writer's QoS is incompatible ({}; {} such writers so far): it is heard only "
                 "through the lenient reader (logged 'heard with lenient QoS') if it offers RELIABLE and XCDR1, else "
                 "not at all. A source should offer RELIABLE, TRANSIENT_LOCAL, liveliness AUTOMATIC with a lease of at "
                 "most 1 s and {} (profile tma_states_writer, docs/dds-interface.md)",
                 policy, total,
                 requested ? fmt::format("a Deadline of at most {:.3f} s", *requested) : std::string("any Deadline"));
  };
  // Heard with a warning rather than ignored (issue 17): strictness buys a source late-joiner
  // state and quick loss detection, but a vendor-default writer (VOLATILE, no lease, no
  // Deadline) still carries good states. Its samples go through the same picture, limits
  // and checks as any other source's; only the strict reader's guarantees are missing.
  sh.on_lenient_writer = [this](const std::string& writer, std::uint32_t total, const std::string& mismatch) {
    lenient_writers_ = total;
    spdlog::warn("states reader: writer {} heard with lenient QoS: {} ({} such writers so far). Its states are "
                 "checked and advised as any source's, but a restarted service waits for its next sample and a dead "
                 "writer or a late sample is noticed only by staleness (docs/dds-interface.md) [logged once per writer]",
                 writer, mismatch, total);
  };
  dds::EndpointQos states_qos{"tma_states_reader", requested};
  states_qos.recycle_when_full = true;
  states_qos.lenient = true;
  states_ = std::make_unique<dds::Reader<dds::StateMessage>>(*domain_, config_.dds.topics.states, states_qos, sh);
  if (!realtime) {
    dds::ReaderHandlers<dds::FrameMessage> fh;
    fh.on_sample = [this](dds::FrameMessage&& f) { frames_.push(std::move(f)); };
    frame_reader_ = std::make_unique<dds::Reader<dds::FrameMessage>>(
        *domain_, config_.dds.topics.frames, dds::EndpointQos{"tma_frames_reader", std::nullopt}, fh);
  }
  spdlog::info("{}: domain {}, network {}, DDS-Security {}, {} clock, interval {} s at rate {} ({:.3f} s wall), backend {}, L={}, J_max={}",
               config_.name, config_.dds.domain, config_.dds.network,
               config_.dds.security.enabled ? "on (" + config_.dds.security.dir + ", role service)" : std::string("off"),
               realtime ? "realtime" : "lockstep", config_.interval_s(),
               config_.clock.rate, wall_interval_s, worker_->backend_name(), config_.solver.smc.particles,
               config_.solver.smc.iterations);
}

AdvisoryService::~AdvisoryService() {
  // Readers first (they feed the picture), then the worker, then the writers and domain.
  frame_reader_.reset();
  states_.reset();
  worker_.reset();
  status_.reset();
  advisories_.reset();
  domain_.reset();
}

void AdvisoryService::run() {
  if (config_.clock.mode == ClockMode::Realtime) run_realtime();
  else run_lockstep();
  spdlog::info("{}: stopped after {} updates", config_.name, updates_done_);
}

bool AdvisoryService::wait_for_first_sample() {
  spdlog::info("waiting for aircraft states on '{}'", config_.dds.topics.states);
  while (!stop_.requested()) {
    if (picture_->wait_for_any(steady_clock::now() + kStopSlice)) return true;
  }
  return false;
}

void AdvisoryService::run_realtime() {
  if (!wait_for_first_sample()) return;
  const nanoseconds period = to_wall(config_.interval_s(), config_.clock.rate);
  const nanoseconds budget = duration_cast<nanoseconds>(period * config_.clock.budget_fraction);
  const nanoseconds publish = duration_cast<nanoseconds>(period * config_.clock.publish_fraction);
  const nanoseconds silence = to_wall(config_.picture.stale_after_s, config_.clock.rate);
  const nanoseconds coast = to_wall(config_.picture.coast_s, config_.clock.rate);
  // Phase-locked to the first sample: a source on its own cycle (tma-plant, a radar) has just
  // sent, so each update solves on fresh states and publishes before the next cycle.
  UpdateClock clock(period, steady_clock::now() + duration_cast<nanoseconds>(period * config_.clock.phase_fraction));
  while (!stop_.requested()) {
    const UpdateClock::Tick tick = clock.next(steady_clock::now());
    if (tick.skipped > 0) spdlog::warn("update loop fell behind: {} ticks skipped", tick.skipped);
    missed_ticks_ = clock.skipped_total();
    if (stop_.wait_until(tick.at)) return;
    update(static_cast<std::uint32_t>(tick.index), picture_->take_active(tick.at, silence, coast), tick.at + budget,
           tick.at + publish, false);
    if (options_.max_updates && updates_done_ >= *options_.max_updates) return;
  }
}

void AdvisoryService::run_lockstep() {
  std::optional<std::uint32_t> last;  // the last frame advised, of run `run`
  std::uint64_t run = 0;
  spdlog::info("lockstep: waiting for frames on '{}'", config_.dds.topics.frames);
  while (!stop_.requested()) {
    std::optional<dds::FrameMessage> f = frames_.pop(steady_clock::now() + kStopSlice);
    if (!f) continue;
    // A frame of the same run at or before the last is a repeat (the latest frame is kept
    // for late joiners, so a re-match delivers it again): already advised.
    if (last && f->run == run && f->frame <= *last) continue;
    const bool new_run = last && f->run != run;
    picture_->set_frame_time(f->time_s);
    if (new_run) {
      spdlog::info("frame {}: a new run of the source (the last ended at frame {}): its plans are forgotten",
                   f->frame, *last);
      plans_.clear();
      // A source killed before it disposed of its aircraft (SIGKILL) left them in the
      // picture, ahead in time; the new run's samples were rejected against them, and held.
      const RunRestart r = picture_->restart_run(f->ids, f->time_s);
      if (r.dropped > 0 || r.admitted > 0) {
        spdlog::info("frame {}: {} aircraft of the last run left the picture; {} held samples of this run admitted",
                     f->frame, r.dropped, r.admitted);
      }
    }
    const SteadyTime give_up = steady_clock::now() + duration_cast<nanoseconds>(duration<double>(config_.clock.frame_wait_s));
    bool complete = false;
    while (!complete && !stop_.requested() && steady_clock::now() < give_up) {
      complete = picture_->wait_for_frame(f->ids, f->time_s, std::min(give_up, steady_clock::now() + kStopSlice));
    }
    if (stop_.requested()) return;
    if (!complete) spdlog::warn("frame {}: not every listed state arrived within {} s", f->frame, config_.clock.frame_wait_s);
    update(f->frame, picture_->take_frame(f->ids, f->time_s), std::nullopt, std::nullopt, new_run);
    last = f->frame;
    run = f->run;
    if (options_.max_updates && updates_done_ >= *options_.max_updates) return;
  }
}

std::vector<ActiveAircraft> AdvisoryService::controller_input(const std::vector<Track>& tracks) const {
  std::vector<ActiveAircraft> in;
  in.reserve(tracks.size());
  for (const Track& t : tracks) {
    ActiveAircraft a;
    a.id = t.id;
    a.role = t.role;
    a.state = t.state;
    a.perf_index = t.type.perf_index;
    // A departure without a known exit bearing keeps the runway heading.
    a.desired_bearing_rad = std::isnan(t.intent.desired_bearing_rad) ? departure_runway_chi_rad_ : t.intent.desired_bearing_rad;
    if (std::isfinite(t.intent.target_alt_m)) a.target_alt_m = t.intent.target_alt_m;
    if (std::isfinite(t.intent.target_tas_mps)) a.target_tas_mps = t.intent.target_tas_mps;
    a.emergency = t.emergency && t.role == Role::Arrival;
    in.push_back(a);
  }
  return in;
}

namespace {

/// Up to 8 ids of `ids`, space-separated, then " ..." if there are more.
std::string id_list(const std::vector<std::string>& ids) {
  std::string out;
  for (std::size_t i = 0; i < ids.size() && i < 8; ++i) out += (i == 0 ? "" : " ") + log_text(ids[i]);
  return ids.size() > 8 ? out + " ..." : out;
}

}  // namespace

void AdvisoryService::log_coasting_changes(std::uint32_t k, std::vector<std::string> now) {
  // Once when an aircraft starts coasting and once when it stops (heard again, or gone past
  // the coasting limit), not every update it coasts.
  std::sort(now.begin(), now.end());
  std::vector<std::string> started, ended;
  std::set_difference(now.begin(), now.end(), coasting_.begin(), coasting_.end(), std::back_inserter(started));
  std::set_difference(coasting_.begin(), coasting_.end(), now.begin(), now.end(), std::back_inserter(ended));
  if (!started.empty()) {
    spdlog::info("update {}: {} aircraft not heard for over {} s, planned from their last state flown on "
                 "(coasting, {} in all): {}", k, started.size(), config_.picture.stale_after_s, now.size(),
                 id_list(started));
  }
  if (!ended.empty()) {
    spdlog::info("update {}: {} aircraft no longer coasting (heard again, or dropped past {} s): {}", k,
                 ended.size(), config_.picture.coast_s, id_list(ended));
  }
  coasting_ = std::move(now);
}

void AdvisoryService::update(std::uint32_t k, const std::vector<Track>& heard, std::optional<SteadyTime> budget_end,
                             std::optional<SteadyTime> publish_by, bool new_run) {
  const SteadyTime started = steady_clock::now();
  // Aircraft of a source over its limits or on probation (source_book.hpp), and once-heard
  // tracks of a source of such (Track::unconfirmed), are not advised: they never take the
  // optimiser's or the network's time from the aircraft of sources within their limits.
  std::vector<Track> all_tracks;
  all_tracks.reserve(heard.size());
  for (const Track& t : heard) {
    if (!t.source_over_limit && !t.source_on_probation && !t.unconfirmed) all_tracks.push_back(t);
  }
  const int unadvised = static_cast<int>(heard.size() - all_tracks.size());
  // One instant for all (common_instant.hpp); a gap beyond the coasting limit cannot occur
  // among active tracks, and is not extrapolated further.
  const std::size_t late = bring_to_common_instant(
      all_tracks, config_.picture.coast_s,
      [this, k](const Track& t, double gap_s) {
        return builder_->dead_reckoned(t, gap_s, k, plans_.flown_from(t.id, t.time_s, config_.solver.model.dt_s));
      });
  if (late > 0) spdlog::debug("update {}: {} aircraft dead-reckoned to the newest sample's time", k, late);
  std::vector<std::string> coasting;
  for (const Track& t : all_tracks) {
    if (t.coasting) coasting.push_back(t.id);
  }
  const int coasting_count = static_cast<int>(coasting.size());
  log_coasting_changes(k, std::move(coasting));
  // The problem holds at most kMaxAircraft; the rest get hold advisories (priority.hpp).
  std::vector<AircraftState> states;
  states.reserve(all_tracks.size());
  for (const Track& t : all_tracks) states.push_back(t.state);
  const Runway& rwy = config_.airport.runway(config_.airport.arrival_runway);
  const std::vector<std::size_t> chosen = choose_for_optimiser(states, static_cast<std::size_t>(kMaxAircraft),
                                                               rwy.threshold_x_m, rwy.threshold_y_m);
  const int over_capacity = static_cast<int>(all_tracks.size() - chosen.size());
  if (over_capacity > 0) {
    spdlog::warn("update {}: {} aircraft, the optimiser takes {}: {} furthest from the runway and from other "
                 "aircraft get hold advisories", k, all_tracks.size(), kMaxAircraft, over_capacity);
  }
  std::vector<Track> tracks;
  std::vector<int> plan_of(all_tracks.size(), -1);  // index into the solve's plans
  for (std::size_t c = 0; c < chosen.size(); ++c) {
    plan_of[chosen[c]] = static_cast<int>(c);
    tracks.push_back(all_tracks[chosen[c]]);
  }

  std::optional<SolveOutcome> out;
  if (worker_->submit(SolveJob{k, controller_input(tracks), budget_end, new_run})) {
    warned_busy_ = false;
    out = worker_->wait(k, publish_by);
    if (!out) spdlog::warn("update {}: solve not done by the publication deadline: fallback advisories", k);
    else if (!out->result.status.ok) spdlog::warn("update {}: solve failed ({}): fallback advisories", k, out->result.status.reason);
  } else if (!warned_busy_) {
    spdlog::warn("update {}: the previous solve is still running: fallback advisories until it ends", k);
    warned_busy_ = true;
  }
  const bool solved = out && out->result.status.ok && out->result.plans.size() == tracks.size();

  std::vector<dds::AdvisoryMessage> advisories;
  dds::StatusMessage status;
  for (std::size_t i = 0; i < all_tracks.size(); ++i) {
    const Track& t = all_tracks[i];
    if (solved && plan_of[i] >= 0) {
      const AircraftPlan& plan = out->result.plans[static_cast<std::size_t>(plan_of[i])];
      advisories.push_back(builder_->solved(t, plan, k, out->result));
      plans_.record(t.id, k, t.time_s, plan.controls);
      ++status.solved_advisories;
      continue;
    }
    std::optional<std::vector<Control>> shifted = plans_.shifted(t.id, k);
    advisories.push_back(shifted ? builder_->fallback(t, *shifted, dds::PlanSource::Shifted, k)
                                 : builder_->fallback(t, builder_->hold(t), dds::PlanSource::Hold, k));
    ++status.fallback_advisories;
  }
  status.predicted_conflicts = mark_predicted_conflicts(advisories, config_.solver.model.separation);
  publish(advisories);

  std::vector<std::string> ids;
  for (const Track& t : all_tracks) ids.push_back(t.id);
  plans_.keep_only(ids);
  const std::set<std::string> now_advised(ids.begin(), ids.end());
  for (const std::string& gone : advised_) {
    if (now_advised.count(gone) == 0) advisories_->dispose(gone);
  }
  advised_ = ids;

  status.service = config_.name.substr(0, dds::IdlBounds::id_chars);
  status.update = k;
  // The newest sample advised (what a display pairs with its own ticks); a sample from the
  // future is never among them (source_clock.hpp).
  for (const Track& t : all_tracks) status.picture_time_s = std::max(status.picture_time_s, t.time_s);
  status.solve_ms = out ? out->result.solve_ms : duration<double, std::milli>(steady_clock::now() - started).count();
  status.budget_ms = budget_end ? duration<double, std::milli>(*budget_end - started).count() : 0.0;
  status.iterations = out ? out->result.iterations_done : 0;
  status.stopped_early = out && out->result.stopped_early;
  // Met only when every aircraft that needed a plan got a real one, on time.
  status.deadline_met = solved && over_capacity == 0 && (!publish_by || steady_clock::now() <= *publish_by);
  status.backend = worker_->backend_name();
  status.active_aircraft = static_cast<int>(all_tracks.size());
  status.advisories = static_cast<int>(advisories.size());
  status.held_over_capacity = solved ? over_capacity : 0;
  status.unadvised_aircraft = unadvised;
  status.coasting_aircraft = coasting_count;
  status.infeasible_aircraft = solved ? out->result.infeasible_aircraft : 0;
  status.surrogate_aircraft = static_cast<int>(
      std::count_if(all_tracks.begin(), all_tracks.end(), [](const Track& t) { return t.type.surrogate; }));
  status.missed_ticks = static_cast<std::uint32_t>(missed_ticks_);
  const auto r = picture_->rejections();
  status.rejected = dds::RejectionCounts{r[0], r[1], r[2], r[3], r[4], r[5], r[6], r[7], r[8], r[9]};
  status.dds_rejected_samples = dds_refused_.load();
  status.dds_lost_samples = dds_lost_.load();
  status.incompatible_state_writers = incompatible_writers_.load();
  status.lenient_state_writers = lenient_writers_.load();
  status.update_interval_s = config_.clock.mode == ClockMode::Realtime ? config_.interval_s() : 0.0;
  status.clock_rate = config_.clock.rate;
  fill_sources(status);
  const dds::WriteResult w = status_->write(status);
  if (!w.ok) spdlog::error("update {}: status not published: {}", k, w.error);
  ++updates_done_;
  if (on_update_) on_update_(status);
}

void AdvisoryService::fill_sources(dds::StatusMessage& status) const {
  std::vector<SourceStats> sources = picture_->source_stats(steady_clock::now());
  status.sources = static_cast<int>(sources.size());
  status.sources_over_limit = static_cast<int>(picture_->sources_over_limit());
  // The IDL holds 16: the sources with the most rejections (the ones to look at) first.
  std::stable_sort(sources.begin(), sources.end(),
                   [](const SourceStats& a, const SourceStats& b) { return a.rejected > b.rejected; });
  if (sources.size() > dds::IdlBounds::status_sources) sources.resize(dds::IdlBounds::status_sources);
  for (const SourceStats& s : sources) {
    status.source_status.push_back(dds::SourceStatusMessage{s.source.substr(0, dds::IdlBounds::source_chars), s.aircraft,
                                                            s.accepted, s.rejected, s.over_limit_rejected, s.future,
                                                            s.over_limit, s.on_probation});
  }
}

void AdvisoryService::publish(std::vector<dds::AdvisoryMessage>& advisories) {
  for (const dds::AdvisoryMessage& a : advisories) {
    const dds::WriteResult w = advisories_->write(a);
    if (!w.ok) spdlog::error("advisory for {} not published: {}", log_text(a.id), w.error);
  }
}

} // namespace tma::service
