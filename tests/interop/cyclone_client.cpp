#include "cyclone_client.hpp"

#include <cmath>
#include <cstring>
#include <stdexcept>

namespace tma::interop {

namespace {

// The interface's topic names (config/service/*.yaml dds.topics, docs/dds-interface.md).
constexpr const char* kStatesTopic = "tma/aircraft_states";
constexpr const char* kAdvisoriesTopic = "tma/advisories";
constexpr const char* kStatusTopic = "tma/service_status";

dds_entity_t check(dds_entity_t e, const char* what) {
  if (e < 0) throw std::runtime_error(std::string("cyclone: cannot create ") + what + ": " + dds_strretcode(e));
  return e;
}

/// The QoS of the service's profiles (config/service/qos.xml), in Cyclone terms: reliable,
/// transient-local, the latest `depth` per instance, XCDR1 (what Fast DDS 2.9 writes and
/// reads; Cyclone 0.10 would offer XCDR2 for some types on its own).
dds_qos_t* interface_qos(int depth) {
  dds_qos_t* q = dds_create_qos();
  dds_qset_reliability(q, DDS_RELIABILITY_RELIABLE, DDS_SECS(1));
  dds_qset_durability(q, DDS_DURABILITY_TRANSIENT_LOCAL);
  dds_qset_history(q, DDS_HISTORY_KEEP_LAST, depth);
  const dds_data_representation_id_t xcdr1[] = {DDS_DATA_REPRESENTATION_XCDR1};
  dds_qset_data_representation(q, 1, xcdr1);
  return q;
}

/// Copies the samples `reader` holds to `on_valid` / `on_gone` (instance no longer alive,
/// with the key fields of the sample set), in loaned batches.
template <class Sample, class OnValid, class OnGone>
void take_all(dds_entity_t reader, OnValid on_valid, OnGone on_gone) {
  constexpr std::size_t kBatch = 64;
  void* samples[kBatch] = {};
  dds_sample_info_t infos[kBatch];
  for (;;) {
    samples[0] = nullptr;  // a null first pointer asks Cyclone for a loan
    const dds_return_t n = dds_take(reader, samples, infos, kBatch, kBatch);
    if (n <= 0) return;
    for (dds_return_t i = 0; i < n; ++i) {
      const Sample& s = *static_cast<const Sample*>(samples[i]);
      if (infos[i].valid_data) on_valid(s);
      else if (infos[i].instance_state != DDS_IST_ALIVE) on_gone(s, infos[i].instance_state);
    }
    dds_return_loan(reader, samples, n);
  }
}

void note_non_finite(std::string& where, const std::string& name, double v) {
  if (where.empty() && !std::isfinite(v)) where = name;
}

void note_control(std::string& where, const std::string& prefix, const tma_idl_PlanControl& c) {
  note_non_finite(where, prefix + ".throttle", c.throttle);
  note_non_finite(where, prefix + ".thrust_n", c.thrust_n);
  note_non_finite(where, prefix + ".bank_rad", c.bank_rad);
  note_non_finite(where, prefix + ".climb_rad", c.climb_rad);
  note_non_finite(where, prefix + ".speed_brake", c.speed_brake);
}

}  // namespace

std::string first_non_finite(const tma_idl_Advisory& a) {
  std::string where;
  note_non_finite(where, "valid_from_s", a.valid_from_s);
  note_non_finite(where, "step_s", a.step_s);
  note_control(where, "next", a.next);
  note_non_finite(where, "terms.heading_deg", a.terms.heading_deg);
  note_non_finite(where, "terms.altitude_ft", a.terms.altitude_ft);
  note_non_finite(where, "terms.speed_kt", a.terms.speed_kt);
  note_non_finite(where, "terms.vertical_rate_fpm", a.terms.vertical_rate_fpm);
  for (std::uint32_t i = 0; i < a.trajectory._length; ++i) {
    const tma_idl_PlanStep& p = a.trajectory._buffer[i];
    const std::string at = "trajectory[" + std::to_string(i) + "]";
    note_non_finite(where, at + ".time_s", p.time_s);
    note_control(where, at + ".control", p.control);
    note_non_finite(where, at + ".x_m", p.x_m);
    note_non_finite(where, at + ".y_m", p.y_m);
    note_non_finite(where, at + ".z_m", p.z_m);
    note_non_finite(where, at + ".tas_mps", p.tas_mps);
    note_non_finite(where, at + ".heading_deg", p.heading_deg);
    note_non_finite(where, at + ".mass_kg", p.mass_kg);
  }
  const tma_idl_CostTerms& c = a.costs;
  for (const double v : {c.total, c.bearing, c.fuel, c.altitude, c.speed, c.heading, c.descent}) {
    note_non_finite(where, "costs", v);
  }
  if (a.trajectory._length == 0 && where.empty()) where = "trajectory (empty)";
  return where;
}

CycloneClient::CycloneClient(int domain, double state_deadline_s) {
  // Cyclone's defaults (and the caller's CYCLONEDDS_URI, e.g. its network interfaces):
  // no key hash is sent with samples or disposals, as a third party would leave it.
  participant_ = check(dds_create_participant(static_cast<dds_domainid_t>(domain), nullptr, nullptr), "a participant");
  const dds_entity_t states_topic = check(dds_create_topic(participant_, &tma_idl_AircraftState_desc, kStatesTopic, nullptr, nullptr), kStatesTopic);
  const dds_entity_t advisories_topic =
      check(dds_create_topic(participant_, &tma_idl_Advisory_desc, kAdvisoriesTopic, nullptr, nullptr), kAdvisoriesTopic);
  const dds_entity_t status_topic = check(dds_create_topic(participant_, &tma_idl_ServiceStatus_desc, kStatusTopic, nullptr, nullptr), kStatusTopic);

  // Readers keep every sample until taken (a recorder, tma_advisories_recorder): the test
  // judges each one. Their liveliness and Deadline are left at Cyclone's defaults
  // (infinite), which any writer satisfies.
  dds_qos_t* rq = interface_qos(64);
  advisory_reader_ = check(dds_create_reader(participant_, advisories_topic, rq, nullptr), "the advisories reader");
  state_reader_ = check(dds_create_reader(participant_, states_topic, rq, nullptr), "the states reader");
  status_reader_ = check(dds_create_reader(participant_, status_topic, rq, nullptr), "the status reader");
  dds_delete_qos(rq);

  // tma_states_writer: the latest state per aircraft, liveliness AUTOMATIC with a 1 s lease,
  // a Deadline of at most 1.5 update intervals (wall) as the service requests.
  dds_qos_t* wq = interface_qos(1);
  dds_qset_liveliness(wq, DDS_LIVELINESS_AUTOMATIC, DDS_SECS(1));
  dds_qset_deadline(wq, static_cast<dds_duration_t>(state_deadline_s * 1e9));
  state_writer_ = check(dds_create_writer(participant_, states_topic, wq, nullptr), "the states writer");
  dds_delete_qos(wq);
  // What a client that keeps every default gets: reliable but VOLATILE, no lease, no Deadline.
  default_state_writer_ = check(dds_create_writer(participant_, states_topic, nullptr, nullptr), "the default-QoS states writer");

  waitset_ = check(dds_create_waitset(participant_), "a waitset");
  for (const dds_entity_t r : {advisory_reader_, state_reader_, status_reader_}) {
    const dds_entity_t cond = check(dds_create_readcondition(r, DDS_ANY_STATE), "a read condition");
    dds_waitset_attach(waitset_, cond, r);
  }
}

CycloneClient::~CycloneClient() { dds_delete(participant_); }

void CycloneClient::poll(std::chrono::milliseconds wait) {
  dds_waitset_wait(waitset_, nullptr, 0, DDS_MSECS(wait.count()));
  take_advisories();
  take_states();
  take_statuses();
}

void CycloneClient::take_advisories() {
  take_all<tma_idl_Advisory>(
      advisory_reader_,
      [this](const tma_idl_Advisory& a) { advisories.push_back(ReceivedAdvisory{a.id, a.update, first_non_finite(a), Clock::now()}); },
      [this](const tma_idl_Advisory& a, dds_instance_state_t st) { advisories_gone.emplace(a.id, Gone{st, Clock::now()}); });
}

void CycloneClient::take_states() {
  take_all<tma_idl_AircraftState>(
      state_reader_,
      [this](const tma_idl_AircraftState& s) {
        states[s.id] = LastState{s.time_s, Clock::now()};
        states_gone.erase(s.id);  // the same id back (a next run)
      },
      [this](const tma_idl_AircraftState& s, dds_instance_state_t st) { states_gone.emplace(s.id, Gone{st, Clock::now()}); });
}

void CycloneClient::take_statuses() {
  take_all<tma_idl_ServiceStatus>(
      status_reader_,
      [this](const tma_idl_ServiceStatus& s) {
        tma_idl_ServiceStatus copy = s;
        copy.source_status = {};  // the loan's buffer is returned
        statuses.push_back(copy);
      },
      [](const tma_idl_ServiceStatus&, dds_instance_state_t) {});
}

bool CycloneClient::write_state(const tma_idl_AircraftState& s) { return dds_write(state_writer_, &s) == DDS_RETCODE_OK; }

bool CycloneClient::write_state_default_qos(const tma_idl_AircraftState& s) {
  return dds_write(default_state_writer_, &s) == DDS_RETCODE_OK;
}

bool CycloneClient::dispose_state(const std::string& id) {
  tma_idl_AircraftState key{};
  std::strncpy(key.id, id.c_str(), sizeof key.id - 1);
  return dds_dispose(state_writer_, &key) == DDS_RETCODE_OK && dds_unregister_instance(state_writer_, &key) == DDS_RETCODE_OK;
}

}  // namespace tma::interop
