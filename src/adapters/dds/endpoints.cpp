#include "endpoints.hpp"

#include <algorithm>
#include <atomic>
#include <cstdint>
#include <cstdio>
#include <map>
#include <optional>
#include <stdexcept>
#include <thread>

#include <fastdds/dds/core/condition/GuardCondition.hpp>
#include <fastdds/dds/core/condition/StatusCondition.hpp>
#include <fastdds/dds/core/condition/WaitSet.hpp>
#include <fastdds/dds/core/LoanableSequence.hpp>
#include <fastdds/dds/core/status/StatusMask.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/publisher/qos/DataWriterQos.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/subscriber/qos/DataReaderQos.hpp>

#include "advisory_conversion.hpp"
#include "clean_key_type.hpp"
#include "decode_or_drop.hpp"
#include "domain_impl.hpp"
#include "frame_conversion.hpp"
#include "key_payload.hpp"
#include "state_conversion.hpp"
#include "status_conversion.hpp"
#include "tma_idl/advisoryPubSubTypes.h"
#include "tma_idl/aircraft_statePubSubTypes.h"
#include "tma_idl/service_statusPubSubTypes.h"
#include "tma_idl/surveillance_framePubSubTypes.h"

namespace tma::dds {

namespace fdds = eprosima::fastdds::dds;
using eprosima::fastrtps::types::ReturnCode_t;

namespace {

/// IDL type, generated type support and key of each message.
template <class Message> struct Traits;

template <> struct Traits<StateMessage> {
  using Idl = tma_idl::AircraftState;
  using PubSub = CleanKeyType<DecodeOrDrop<tma_idl::AircraftStatePubSubType>>;
  static constexpr bool keyed = true;
  static std::string id_of(const Idl& s) { return s.id().to_string(); }
  static Idl key_sample(const std::string& id) { Idl s; s.id(id); return s; }
};

/// The writer of a sample as the picture's source id: the publication handle (the writer's
/// GUID) in hex.
std::string writer_id(const fdds::InstanceHandle_t& h) {
  static constexpr char kHex[] = "0123456789abcdef";
  std::string s;
  for (std::size_t i = 0; i < 16; ++i) {
    const auto b = static_cast<unsigned>(h.value[i]);
    s += kHex[(b >> 4) & 0xf];
    s += kHex[b & 0xf];
  }
  return s;
}

template <class Message> void stamp_writer(Message&, const std::string&) {}
inline void stamp_writer(StateMessage& m, const std::string& writer) { m.writer = writer; }

template <> struct Traits<AdvisoryMessage> {
  using Idl = tma_idl::Advisory;
  using PubSub = CleanKeyType<DecodeOrDrop<tma_idl::AdvisoryPubSubType>>;
  static constexpr bool keyed = true;
  static std::string id_of(const Idl& a) { return a.id().to_string(); }
  static Idl key_sample(const std::string& id) { Idl a; a.id(id); return a; }
};

template <> struct Traits<FrameMessage> {
  using Idl = tma_idl::SurveillanceFrame;
  using PubSub = DecodeOrDrop<tma_idl::SurveillanceFramePubSubType>;
  static constexpr bool keyed = false;
  static std::string id_of(const Idl&) { return {}; }
  static Idl key_sample(const std::string&) { return {}; }
};

template <> struct Traits<StatusMessage> {
  using Idl = tma_idl::ServiceStatus;
  using PubSub = DecodeOrDrop<tma_idl::ServiceStatusPubSubType>;
  static constexpr bool keyed = false;
  static std::string id_of(const Idl&) { return {}; }
  static Idl key_sample(const std::string&) { return {}; }
};

eprosima::fastrtps::Duration_t seconds(double s) { return eprosima::fastrtps::Duration_t(static_cast<long double>(s)); }

/// The data representation every endpoint declares: XCDR1 only (issue 17). Fast DDS 2.9
/// leaves the list empty by default and then sends no DATA_REPRESENTATION in discovery; its
/// matching takes an empty writer list as compatible with a reader that asks for XCDR2 only,
/// which would then be matched yet mute. XCDR2 is not accepted either: Fast CDR 1.0.26 (what
/// fastddsgen 2.3's types serialize with) has only CORBA and DDS CDR, no XCDR2 encoding, so
/// an XCDR2 payload would throw in deserialize (dropped by DecodeOrDrop): refused at matching
/// instead, where both sides report it as an incompatible DATA_REPRESENTATION.
void declare_representation(fdds::DataWriterQos& qos) {
  qos.representation().m_value = {fdds::XCDR_DATA_REPRESENTATION};
}
void declare_representation(fdds::DataReaderQos& qos) {
  qos.type_consistency().representation.m_value = {fdds::XCDR_DATA_REPRESENTATION};
}

template <class Qos>
void apply(const EndpointQos& q, Qos& qos) {
  declare_representation(qos);
  // Data sharing off on every endpoint (Fast DDS turns it on by itself between processes of
  // one host for types of bounded size): its segments are guarded by interprocess mutexes,
  // and a peer killed while it held one made the service's reader throw "Interprocess mutex
  // timeout when locking. Possible deadlock: owner died" and terminate (seen with a lockstep
  // source killed by SIGKILL, ClosedLoopDds.LockstepRunAfterTheSourceWasKilled...). A source
  // that dies must never take the service with it; samples go over UDP (qos.xml).
  qos.data_sharing().off();
  if (q.deadline_s) {
    if (!(*q.deadline_s > 0.0)) throw std::runtime_error("dds: deadline of profile '" + q.profile + "' must be > 0 s");
    qos.deadline().period = seconds(*q.deadline_s);
  }
}

/// The policy named in an incompatible-QoS status, as the XML profiles spell it.
const char* policy_name(fdds::QosPolicyId_t id) {
  switch (id) {
    case fdds::DURABILITY_QOS_POLICY_ID: return "DURABILITY";
    case fdds::DEADLINE_QOS_POLICY_ID: return "DEADLINE";
    case fdds::LIVELINESS_QOS_POLICY_ID: return "LIVELINESS";
    case fdds::RELIABILITY_QOS_POLICY_ID: return "RELIABILITY";
    case fdds::OWNERSHIP_QOS_POLICY_ID: return "OWNERSHIP";
    case fdds::DESTINATIONORDER_QOS_POLICY_ID: return "DESTINATION_ORDER";
    case fdds::PRESENTATION_QOS_POLICY_ID: return "PRESENTATION";
    case fdds::LATENCYBUDGET_QOS_POLICY_ID: return "LATENCY_BUDGET";
    case fdds::DATAREPRESENTATION_QOS_POLICY_ID: return "DATA_REPRESENTATION";
    default: return "another policy";
  }
}

std::vector<std::string> representation_names(const std::vector<fdds::DataRepresentationId_t>& ids) {
  std::vector<std::string> names;
  for (const fdds::DataRepresentationId_t id : ids) {
    names.push_back(id == fdds::XCDR_DATA_REPRESENTATION    ? "XCDR1"
                    : id == fdds::XCDR2_DATA_REPRESENTATION ? "XCDR2"
                                                            : "XML");
  }
  return names;
}

/// Polls a matched count until it reaches `count` (discovery takes 10-20 ms on loopback).
template <class CountFn>
bool wait_for_count(CountFn current, int count, std::chrono::milliseconds timeout) {
  const auto end = std::chrono::steady_clock::now() + timeout;
  while (current() < count) {
    if (std::chrono::steady_clock::now() >= end) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return true;
}

}  // namespace

// ---------------------------------------------------------------------------------------
// Writer

template <class Message>
struct Writer<Message>::Impl {
  fdds::DomainParticipant* participant = nullptr;
  fdds::Publisher* publisher = nullptr;
  fdds::DataWriter* writer = nullptr;
};

template <class Message>
Writer<Message>::Writer(Domain& domain, const std::string& topic, const EndpointQos& qos)
    : impl_(std::make_unique<Impl>()) {
  using T = Traits<Message>;
  Domain::Impl& d = domain.impl();
  impl_->participant = d.participant;
  fdds::Topic* t = d.topic(topic, fdds::TypeSupport(new typename T::PubSub()));
  impl_->publisher = d.participant->create_publisher(fdds::PUBLISHER_QOS_DEFAULT);
  if (impl_->publisher == nullptr) throw std::runtime_error("dds: cannot create a publisher for '" + topic + "'");
  fdds::DataWriterQos wq;
  if (impl_->publisher->get_datawriter_qos_from_profile(qos.profile, wq) != ReturnCode_t::RETCODE_OK) {
    d.participant->delete_publisher(impl_->publisher);
    throw std::runtime_error(d.qos_file + ": no data_writer profile '" + qos.profile + "'");
  }
  apply(qos, wq);
  impl_->writer = impl_->publisher->create_datawriter(t, wq);
  if (impl_->writer == nullptr) {
    d.participant->delete_publisher(impl_->publisher);
    throw std::runtime_error("dds: cannot create a writer on '" + topic + "' with profile '" + qos.profile + "'");
  }
}

template <class Message>
Writer<Message>::~Writer() {
  impl_->publisher->delete_contained_entities();
  impl_->participant->delete_publisher(impl_->publisher);
}

template <class Message>
WriteResult Writer<Message>::write(const Message& m) {
  // Fixed strings would truncate and an oversized bounded sequence fails write() silently:
  // check first, so the caller can count and log it.
  std::string why = check_bounds(m);
  if (!why.empty()) return {false, why};
  typename Traits<Message>::Idl sample = to_idl(m);
  if (!impl_->writer->write(&sample)) return {false, "DataWriter::write refused the sample"};
  return {};
}

template <class Message>
WriteResult Writer<Message>::dispose(const std::string& id) {
  if (!Traits<Message>::keyed) return {false, "dispose on an unkeyed topic"};
  typename Traits<Message>::Idl sample = Traits<Message>::key_sample(id);
  if (impl_->writer->dispose(&sample, fdds::HANDLE_NIL) != ReturnCode_t::RETCODE_OK) {
    return {false, "DataWriter::dispose refused instance '" + id + "'"};
  }
  // Unregistered too, so the writer frees the instance (its resource limits count every
  // instance it still knows, disposed or not).
  impl_->writer->unregister_instance(&sample, fdds::HANDLE_NIL);
  return {};
}

template <class Message>
int Writer<Message>::matched_readers() const {
  fdds::PublicationMatchedStatus s;
  impl_->writer->get_publication_matched_status(s);
  return s.current_count;
}

template <class Message>
IncompatibleQos Writer<Message>::offered_incompatible_qos() const {
  fdds::OfferedIncompatibleQosStatus s;
  impl_->writer->get_offered_incompatible_qos_status(s);
  IncompatibleQos q;
  q.total = s.total_count;
  if (q.total > 0) q.last_policy = policy_name(s.last_policy_id);
  return q;
}

template <class Message>
bool Writer<Message>::wait_for_readers(int count, std::chrono::milliseconds timeout) const {
  return wait_for_count([this] { return matched_readers(); }, count, timeout);
}

template <class Message>
std::vector<std::string> Writer<Message>::data_representations() const {
  return representation_names(impl_->writer->get_qos().representation().m_value);
}

template <class Message>
bool Writer<Message>::wait_for_acknowledgments(std::chrono::nanoseconds timeout) const {
  const auto ns = std::max<std::int64_t>(0, timeout.count());
  const eprosima::fastrtps::Duration_t max_wait(static_cast<std::int32_t>(ns / 1000000000),
                                                static_cast<std::uint32_t>(ns % 1000000000));
  return impl_->writer->wait_for_acknowledgments(max_wait) == ReturnCode_t::RETCODE_OK;
}

// ---------------------------------------------------------------------------------------
// Reader

template <class Message>
struct Reader<Message>::Impl {
  /// When the reader being replaced (recycle) is deleted: once the new one has matched its
  /// writers, polled.
  struct Retiring {
    fdds::DataReader* reader;
    std::chrono::steady_clock::time_point until;
    int writers;
  };
  /// One data reader and its bookkeeping: the strict reader (the profile's QoS), and, where
  /// asked (EndpointQos::lenient), the lenient one beside it. Each is recycled on its own.
  struct Channel {
    bool lenient = false;
    fdds::DataReader* reader = nullptr;
    fdds::DataReaderQos qos;
    /// Kept by the WaitSet thread: reading the status from another thread would reset its
    /// change flag and hide the event from the WaitSet.
    std::atomic<int> matched{0};
    /// Instance handle -> id, learnt from valid samples: Fast DDS 2.9 has no get_key_value,
    /// and a disposal arrives as an invalid sample carrying only the handle.
    std::map<fdds::InstanceHandle_t, std::string> ids;
    std::uint32_t refused = 0, lost = 0;  ///< over recreations
    std::uint32_t refused_base = 0, lost_base = 0;  ///< totals of the readers before this one
    std::uint32_t incompatible = 0, incompatible_base = 0;  ///< writers that could not match, likewise
    std::optional<Retiring> retiring;
  };

  fdds::DomainParticipant* participant = nullptr;
  fdds::Subscriber* subscriber = nullptr;
  const WriterRegistry* registry = nullptr;
  ReaderHandlers<Message> handlers;
  fdds::GuardCondition stop;
  std::thread thread;
  fdds::Topic* topic = nullptr;
  Channel strict;
  /// Created when the strict reader first reports a writer it cannot match (while every
  /// source matches, there is no second reader: it would take every sample twice, and under
  /// a flood of ids (issue 22) that doubled the reader thread's work and real aircraft went
  /// unadvised: 8 aircraft-steps where BadSourcesDds.AFloodOfIdsFromOne... allows 4, in one run).
  std::unique_ptr<Channel> lenient;
  bool lenient_wanted = false;
  bool recycle_when_full = false;
  std::size_t recycle_at = 0;  ///< instances held when a reader is recreated
  /// Lenient channel: per writer, whether its samples are taken from the lenient reader (the
  /// strict one cannot match it). Cleared when the strict reader is recreated (VOLATILE then).
  std::map<fdds::InstanceHandle_t, bool> lenient_writer;
  std::uint32_t lenient_writers = 0;  ///< writers heard through the lenient reader, ever

  void run();
  /// Reads every changed status of `c`, takes its samples, recreates it when full.
  void serve(Channel& c, fdds::WaitSet& waitset);
  /// Takes what `from` (c's reader or the one it replaces) holds, in batches; stops when the
  /// reader must be recreated, or after `max_batches` when it is given.
  void take_all(Channel& c, fdds::DataReader* from, int max_batches = 0);
  static constexpr int kDrainBatches = 64;
  bool create_reader(Channel& c);
  void create_lenient(fdds::WaitSet& waitset);
  void recycle(Channel& c, fdds::WaitSet& waitset, const char* why);
  static constexpr double kRetirePoll_s = 0.02;
  static constexpr double kRetireAfter_s = 3.0;
  void serve_retiring(Channel& c);
  std::uint32_t refused_total() const { return strict.refused + (lenient ? lenient->refused : 0); }
  std::uint32_t lost_total() const { return strict.lost + (lenient ? lenient->lost : 0); }
  /// Whether a sample of this writer taken from the lenient reader is heard: only when the
  /// strict reader cannot match the writer (otherwise the strict reader has it too). A writer
  /// discovery has not told of yet is not heard (it is asked again at its next sample).
  bool heard_leniently(const fdds::InstanceHandle_t& writer);
  static std::string id_of(const Channel& c, const fdds::InstanceHandle_t& h) {
    const auto it = c.ids.find(h);
    return it == c.ids.end() ? std::string() : it->second;
  }
  /// The instance a disposal or unregistration is for: its handle, or, for another
  /// vendor's writer whose key payload Fast DDS 2.9 took for the handle (key_payload.hpp),
  /// the instance with the id read back from it.
  static std::map<fdds::InstanceHandle_t, std::string>::iterator instance_gone(Channel& c, const fdds::InstanceHandle_t& h) {
    const auto it = c.ids.find(h);
    if (it != c.ids.end()) return it;
    std::uint8_t bytes[16];
    for (std::size_t i = 0; i < 16; ++i) bytes[i] = h.value[i];
    const std::string id = id_from_key_payload(bytes);
    if (id.empty()) return c.ids.end();
    return std::find_if(c.ids.begin(), c.ids.end(), [&id](const auto& entry) { return entry.second == id; });
  }
};

namespace {

std::string duration_text(const eprosima::fastrtps::Duration_t& d) {
  if (d == eprosima::fastrtps::c_TimeInfinite) return "infinite";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3f s", static_cast<double>(d.seconds) + 1e-9 * static_cast<double>(d.nanosec));
  return buf;
}

const char* durability_text(fdds::DurabilityQosPolicyKind k) {
  switch (k) {
    case fdds::VOLATILE_DURABILITY_QOS: return "VOLATILE";
    case fdds::TRANSIENT_LOCAL_DURABILITY_QOS: return "TRANSIENT_LOCAL";
    case fdds::TRANSIENT_DURABILITY_QOS: return "TRANSIENT";
    default: return "PERSISTENT";
  }
}

const char* liveliness_text(fdds::LivelinessQosPolicyKind k) {
  switch (k) {
    case fdds::AUTOMATIC_LIVELINESS_QOS: return "AUTOMATIC";
    case fdds::MANUAL_BY_PARTICIPANT_LIVELINESS_QOS: return "MANUAL_BY_PARTICIPANT";
    default: return "MANUAL_BY_TOPIC";
  }
}

/// Why `offered` cannot match a reader that requests `requested` (DDS's request-offered
/// rules for the policies the lenient reader relaxes, and reliability, which it does not),
/// one clause per policy; empty when it matches.
std::string mismatch(const OfferedQos& offered, const fdds::DataReaderQos& requested) {
  std::string why;
  const auto add = [&why](const std::string& clause) { why += (why.empty() ? "" : "; ") + clause; };
  if (offered.reliability < requested.reliability().kind) {
    add("offered BEST_EFFORT, asks RELIABLE for reliability");
  }
  if (offered.durability < requested.durability().kind) {
    add(std::string("offered ") + durability_text(offered.durability) + ", asks " +
        durability_text(requested.durability().kind) + " for late-joiner state");
  }
  const fdds::LivelinessQosPolicy& live = requested.liveliness();
  if (offered.liveliness < live.kind || offered.lease > live.lease_duration) {
    add(std::string("offered ") + liveliness_text(offered.liveliness) + " with a lease of " +
        duration_text(offered.lease) + ", asks " + liveliness_text(live.kind) + " with at most " +
        duration_text(live.lease_duration) + " for liveliness");
  }
  if (offered.deadline > requested.deadline().period) {
    add("offered a Deadline of " + duration_text(offered.deadline) + ", asks at most " +
        duration_text(requested.deadline().period) + " for deadline");
  }
  return why;
}

}  // namespace

template <class Message>
bool Reader<Message>::Impl::heard_leniently(const fdds::InstanceHandle_t& writer) {
  const auto it = lenient_writer.find(writer);
  if (it != lenient_writer.end()) return it->second;
  const std::optional<OfferedQos> offered = registry->find(writer);
  if (!offered) return false;
  const std::string why = mismatch(*offered, strict.qos);
  const bool heard = !why.empty();
  lenient_writer[writer] = heard;
  if (heard) {
    ++lenient_writers;
    if (handlers.on_lenient_writer) handlers.on_lenient_writer(writer_id(writer), lenient_writers, why);
  }
  return heard;
}

template <class Message>
void Reader<Message>::Impl::run() {
  fdds::WaitSet waitset;
  waitset.attach_condition(strict.reader->get_statuscondition());
  waitset.attach_condition(stop);
  fdds::ConditionSeq active;
  for (;;) {
    // While a recreated reader is being matched, the old one is polled (kRetirePoll).
    const bool polling = strict.retiring || (lenient && lenient->retiring);
    const eprosima::fastrtps::Duration_t wait = polling ? seconds(kRetirePoll_s) : eprosima::fastrtps::c_TimeInfinite;
    const ReturnCode_t woke = waitset.wait(active, wait);
    if (stop.get_trigger_value()) return;
    if (strict.retiring) serve_retiring(strict);
    if (lenient && lenient->retiring) serve_retiring(*lenient);
    if (woke != ReturnCode_t::RETCODE_OK) continue;
    serve(strict, waitset);
    // Also on the wake-up that created it: its first statuses are then read at once.
    if (lenient) serve(*lenient, waitset);
  }
}

template <class Message>
void Reader<Message>::Impl::serve(Channel& c, fdds::WaitSet& waitset) {
  fdds::DataReader* reader = c.reader;
  // Every changed status is read, which resets it; otherwise the WaitSet would spin. The
  // lenient reader reports samples and its resource limits only: matching, liveliness,
  // deadlines and incompatible writers are the strict reader's to tell.
  const fdds::StatusMask changes = reader->get_status_changes();
  if (changes.is_active(fdds::StatusMask::subscription_matched())) {
    fdds::SubscriptionMatchedStatus s;
    reader->get_subscription_matched_status(s);
    c.matched = s.current_count;
    if (!c.lenient && handlers.on_matched) handlers.on_matched(s.current_count);
  }
  if (changes.is_active(fdds::StatusMask::liveliness_changed())) {
    fdds::LivelinessChangedStatus s;
    reader->get_liveliness_changed_status(s);
    if (!c.lenient && handlers.on_liveliness) handlers.on_liveliness(s.alive_count);
  }
  if (changes.is_active(fdds::StatusMask::requested_deadline_missed())) {
    fdds::RequestedDeadlineMissedStatus s;
    reader->get_requested_deadline_missed_status(s);
    if (!c.lenient && handlers.on_deadline_missed) handlers.on_deadline_missed(id_of(c, s.last_instance_handle));
  }
  if (changes.is_active(fdds::StatusMask::requested_incompatible_qos())) {
    fdds::RequestedIncompatibleQosStatus s;
    reader->get_requested_incompatible_qos_status(s);
    c.incompatible = c.incompatible_base + s.total_count;
    if (!c.lenient && handlers.on_incompatible_qos) handlers.on_incompatible_qos(c.incompatible, policy_name(s.last_policy_id));
    if (!c.lenient && lenient_wanted && !lenient) create_lenient(waitset);
  }
  bool full = false;
  if (changes.is_active(fdds::StatusMask::sample_rejected()) || changes.is_active(fdds::StatusMask::sample_lost())) {
    fdds::SampleRejectedStatus r;
    reader->get_sample_rejected_status(r);
    fdds::SampleLostStatus l;
    reader->get_sample_lost_status(l);
    c.refused = c.refused_base + r.total_count;
    c.lost = c.lost_base + static_cast<std::uint32_t>(std::max(0, l.total_count));
    full = r.last_reason == fdds::REJECTED_BY_INSTANCES_LIMIT;
    const char* what = r.last_reason == fdds::REJECTED_BY_INSTANCES_LIMIT ? "refused: instance limit"
                       : r.last_reason == fdds::REJECTED_BY_SAMPLES_LIMIT ? "refused: sample limit"
                       : r.last_reason == fdds::REJECTED_BY_SAMPLES_PER_INSTANCE_LIMIT ? "refused: samples per instance"
                                                                                       : "lost";
    if (handlers.on_refused) handlers.on_refused(refused_total(), lost_total(), c.lenient ? std::string("lenient ") + what : what);
  }
  if (changes.is_active(fdds::StatusMask::data_available())) take_all(c, reader);
  if (recycle_when_full && !c.retiring && (full || c.ids.size() >= recycle_at)) {
    recycle(c, waitset, full ? "refused a sample" : "nearly full");
  }
}

template <class Message>
bool Reader<Message>::Impl::create_reader(Channel& c) {
  // No listener: every status is served by the WaitSet thread.
  c.reader = subscriber->create_datareader(topic, c.qos, nullptr, fdds::StatusMask::none());
  if (c.reader == nullptr) return false;
  c.reader->get_statuscondition().set_enabled_statuses(
      fdds::StatusMask::data_available() << fdds::StatusMask::liveliness_changed()
      << fdds::StatusMask::requested_deadline_missed() << fdds::StatusMask::subscription_matched()
      << fdds::StatusMask::sample_rejected() << fdds::StatusMask::sample_lost()
      << fdds::StatusMask::requested_incompatible_qos());
  return true;
}

template <class Message>
void Reader<Message>::Impl::create_lenient(fdds::WaitSet& waitset) {
  auto c = std::make_unique<Channel>();
  c->lenient = true;
  c->qos = strict.qos;
  c->qos.durability().kind = fdds::VOLATILE_DURABILITY_QOS;
  c->qos.liveliness().kind = fdds::AUTOMATIC_LIVELINESS_QOS;
  c->qos.liveliness().lease_duration = eprosima::fastrtps::c_TimeInfinite;
  c->qos.deadline().period = eprosima::fastrtps::c_TimeInfinite;
  if (!create_reader(*c)) {
    lenient_wanted = false;  // not again for every incompatible writer
    if (handlers.on_refused) handlers.on_refused(refused_total(), lost_total(), "lenient reader could not be created");
    return;
  }
  waitset.attach_condition(c->reader->get_statuscondition());
  lenient = std::move(c);
}

template <class Message>
void Reader<Message>::Impl::recycle(Channel& c, fdds::WaitSet& waitset, const char* why) {
  // Make before break: the new reader is created first and the old one is still taken from
  // until the new one has matched every writer the old one had (or kRetireAfter_s): the
  // writers discover a new reader through discovery, which took over a second under a
  // flood, and meanwhile every source would be silent.
  fdds::DataReader* old = c.reader;
  const int writers = c.matched.load();
  waitset.detach_condition(old->get_statuscondition());
  c.refused_base = c.refused;
  c.lost_base = c.lost;
  c.incompatible_base = c.incompatible;
  const std::size_t held = c.ids.size();
  c.ids.clear();
  c.qos.durability().kind = fdds::VOLATILE_DURABILITY_QOS;
  // A VOLATILE strict reader matches the VOLATILE writers the lenient one heard: ask again.
  if (!c.lenient) lenient_writer.clear();
  if (!create_reader(c)) {
    c.reader = old;  // keep the full one: better than none
    waitset.attach_condition(c.reader->get_statuscondition());
    if (handlers.on_refused) handlers.on_refused(refused_total(), lost_total(), "reader could not be recreated");
    return;
  }
  c.matched = 0;
  waitset.attach_condition(c.reader->get_statuscondition());
  c.retiring = Retiring{old, std::chrono::steady_clock::now() + std::chrono::duration_cast<std::chrono::nanoseconds>(
                                                                     std::chrono::duration<double>(kRetireAfter_s)),
                        writers};
  if (handlers.on_refused) {
    handlers.on_refused(refused_total(), lost_total(),
                        std::string(c.lenient ? "lenient " : "") + "reader recreated (" + why + ", " +
                            std::to_string(held) + " instances)");
  }
}

template <class Message>
void Reader<Message>::Impl::serve_retiring(Channel& c) {
  take_all(c, c.retiring->reader, kDrainBatches);
  if (c.matched.load() < c.retiring->writers && std::chrono::steady_clock::now() < c.retiring->until) return;
  subscriber->delete_datareader(c.retiring->reader);
  c.retiring.reset();
}

template <class Message>
void Reader<Message>::Impl::take_all(Channel& c, fdds::DataReader* from, int max_batches) {
  using T = Traits<Message>;
  // Taken in loaned batches: each take_next_sample call walks the history's instances from
  // the first, so one at a time it is quadratic in the instances held, and a flood of ids
  // (issue 22) held up every source's samples for seconds behind it.
  constexpr std::int32_t kBatch = 256;
  fdds::LoanableSequence<typename T::Idl> samples;
  fdds::SampleInfoSeq infos;
  // A reader to recreate stops taking at once (recycle_when_full).
  const auto must_recycle = [this, &c] { return recycle_when_full && c.ids.size() >= recycle_at; };
  for (int batch = 0; (max_batches > 0 ? batch < max_batches : !must_recycle()) &&
                      from->take(samples, infos, kBatch) == ReturnCode_t::RETCODE_OK;
       ++batch) {
    for (fdds::LoanableCollection::size_type i = 0; i < infos.length(); ++i) {
      const fdds::SampleInfo& info = infos[i];
      // The lenient reader also matches every writer the strict one does: their samples are
      // taken (so they do not fill it) and counted as instances it holds, but only a writer
      // that the strict reader cannot match is heard from it.
      if (info.valid_data) {
        if (T::keyed) c.ids[info.instance_handle] = T::id_of(samples[i]);
        if (c.lenient && !heard_leniently(info.publication_handle)) continue;
        if (handlers.on_sample) {
          Message m = from_idl(samples[i]);
          stamp_writer(m, writer_id(info.publication_handle));
          handlers.on_sample(std::move(m));
        }
      } else if (info.instance_state == fdds::NOT_ALIVE_NO_WRITERS_INSTANCE_STATE) {
        // Its writers left (Fast DDS frees the instance).
        const auto it = instance_gone(c, info.instance_handle);
        if (it != c.ids.end()) c.ids.erase(it);
      } else if (info.instance_state == fdds::NOT_ALIVE_DISPOSED_INSTANCE_STATE) {
        const auto it = instance_gone(c, info.instance_handle);
        if (it == c.ids.end()) continue;
        const std::string id = it->second;
        c.ids.erase(it);
        if (c.lenient && !heard_leniently(info.publication_handle)) continue;
        if (handlers.on_disposed) handlers.on_disposed(id);
      }
    }
    from->return_loan(samples, infos);
  }
}

template <class Message>
Reader<Message>::Reader(Domain& domain, const std::string& topic, const EndpointQos& qos,
                        ReaderHandlers<Message> handlers)
    : impl_(std::make_unique<Impl>()) {
  using T = Traits<Message>;
  Domain::Impl& d = domain.impl();
  impl_->participant = d.participant;
  impl_->registry = d.writers.get();
  impl_->handlers = std::move(handlers);
  fdds::Topic* t = d.topic(topic, fdds::TypeSupport(new typename T::PubSub()));
  impl_->subscriber = d.participant->create_subscriber(fdds::SUBSCRIBER_QOS_DEFAULT);
  if (impl_->subscriber == nullptr) throw std::runtime_error("dds: cannot create a subscriber for '" + topic + "'");
  fdds::DataReaderQos rq;
  if (impl_->subscriber->get_datareader_qos_from_profile(qos.profile, rq) != ReturnCode_t::RETCODE_OK) {
    d.participant->delete_subscriber(impl_->subscriber);
    throw std::runtime_error(d.qos_file + ": no data_reader profile '" + qos.profile + "'");
  }
  apply(qos, rq);
  impl_->topic = t;
  impl_->strict.qos = rq;
  impl_->recycle_when_full = qos.recycle_when_full && T::keyed && rq.resource_limits().max_instances > 0;
  impl_->recycle_at = static_cast<std::size_t>(std::max(1, rq.resource_limits().max_instances / 2));
  const auto fail = [&](const std::string& which) {
    impl_->subscriber->delete_contained_entities();
    d.participant->delete_subscriber(impl_->subscriber);
    throw std::runtime_error("dds: cannot create " + which + " reader on '" + topic + "' with profile '" + qos.profile + "'");
  };
  if (!impl_->create_reader(impl_->strict)) fail("a");
  impl_->lenient_wanted = qos.lenient;
  impl_->thread = std::thread([impl = impl_.get()] { impl->run(); });
}

template <class Message>
Reader<Message>::~Reader() {
  impl_->stop.set_trigger_value(true);
  impl_->thread.join();
  impl_->subscriber->delete_contained_entities();
  impl_->participant->delete_subscriber(impl_->subscriber);
}

template <class Message>
int Reader<Message>::matched_writers() const {
  return impl_->strict.matched.load();
}

template <class Message>
std::vector<std::string> Reader<Message>::data_representations() const {
  return representation_names(impl_->strict.qos.type_consistency().representation.m_value);
}

template <class Message>
bool Reader<Message>::wait_for_writers(int count, std::chrono::milliseconds timeout) const {
  return wait_for_count([this] { return matched_writers(); }, count, timeout);
}

template class Writer<StateMessage>;
template class Writer<FrameMessage>;
template class Writer<AdvisoryMessage>;
template class Writer<StatusMessage>;
template class Reader<StateMessage>;
template class Reader<FrameMessage>;
template class Reader<AdvisoryMessage>;
template class Reader<StatusMessage>;

} // namespace tma::dds
