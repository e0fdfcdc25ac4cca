#include "endpoints.hpp"

#include <algorithm>
#include <atomic>
#include <cstdint>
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
  fdds::DomainParticipant* participant = nullptr;
  fdds::Subscriber* subscriber = nullptr;
  fdds::DataReader* reader = nullptr;
  ReaderHandlers<Message> handlers;
  fdds::GuardCondition stop;
  std::thread thread;
  /// Kept by the WaitSet thread: reading the status from another thread would reset its
  /// change flag and hide the event from the WaitSet.
  std::atomic<int> matched{0};
  /// Instance handle -> id, learnt from valid samples: Fast DDS 2.9 has no get_key_value, and
  /// a disposal arrives as an invalid sample carrying only the handle.
  std::map<fdds::InstanceHandle_t, std::string> ids;
  fdds::Topic* topic = nullptr;
  fdds::DataReaderQos qos;
  bool recycle_when_full = false;
  std::size_t recycle_at = 0;  ///< instances held when the reader is recreated
  std::uint32_t refused = 0, lost = 0;  ///< over recreations
  std::uint32_t refused_base = 0, lost_base = 0;  ///< totals of the readers before this one
  std::uint32_t incompatible = 0, incompatible_base = 0;  ///< writers that could not match, likewise

  void run();
  /// Takes what `from` holds, in batches; stops when the reader must be recreated, or after
  /// `max_batches` when it is given.
  void take_all(fdds::DataReader* from, int max_batches = 0);
  static constexpr int kDrainBatches = 64;
  bool create_reader();
  void recycle(fdds::WaitSet& waitset, const char* why);
  /// The reader being replaced (recycle): polled until the new one has matched its writers.
  struct Retiring {
    fdds::DataReader* reader;
    std::chrono::steady_clock::time_point until;
    int writers;
  };
  std::optional<Retiring> retiring;
  static constexpr double kRetirePoll_s = 0.02;
  static constexpr double kRetireAfter_s = 3.0;
  void serve_retiring();
  std::string id_of(const fdds::InstanceHandle_t& h) const {
    const auto it = ids.find(h);
    return it == ids.end() ? std::string() : it->second;
  }
  /// The instance a disposal or unregistration is for: its handle, or, for another
  /// vendor's writer whose key payload Fast DDS 2.9 took for the handle (key_payload.hpp),
  /// the instance with the id read back from it.
  std::map<fdds::InstanceHandle_t, std::string>::iterator instance_gone(const fdds::InstanceHandle_t& h) {
    const auto it = ids.find(h);
    if (it != ids.end()) return it;
    std::uint8_t bytes[16];
    for (std::size_t i = 0; i < 16; ++i) bytes[i] = h.value[i];
    const std::string id = id_from_key_payload(bytes);
    if (id.empty()) return ids.end();
    return std::find_if(ids.begin(), ids.end(), [&id](const auto& entry) { return entry.second == id; });
  }
};

template <class Message>
void Reader<Message>::Impl::run() {
  fdds::WaitSet waitset;
  waitset.attach_condition(reader->get_statuscondition());
  waitset.attach_condition(stop);
  fdds::ConditionSeq active;
  for (;;) {
    // While a recreated reader is being matched, the old one is polled (kRetirePoll).
    const eprosima::fastrtps::Duration_t wait = retiring ? seconds(kRetirePoll_s) : eprosima::fastrtps::c_TimeInfinite;
    const ReturnCode_t woke = waitset.wait(active, wait);
    if (stop.get_trigger_value()) return;
    if (retiring) serve_retiring();
    if (woke != ReturnCode_t::RETCODE_OK) continue;
    // Every changed status is read, which resets it; otherwise the WaitSet would spin.
    const fdds::StatusMask changes = reader->get_status_changes();
    if (changes.is_active(fdds::StatusMask::subscription_matched())) {
      fdds::SubscriptionMatchedStatus s;
      reader->get_subscription_matched_status(s);
      matched = s.current_count;
      if (handlers.on_matched) handlers.on_matched(s.current_count);
    }
    if (changes.is_active(fdds::StatusMask::liveliness_changed())) {
      fdds::LivelinessChangedStatus s;
      reader->get_liveliness_changed_status(s);
      if (handlers.on_liveliness) handlers.on_liveliness(s.alive_count);
    }
    if (changes.is_active(fdds::StatusMask::requested_deadline_missed())) {
      fdds::RequestedDeadlineMissedStatus s;
      reader->get_requested_deadline_missed_status(s);
      if (handlers.on_deadline_missed) handlers.on_deadline_missed(id_of(s.last_instance_handle));
    }
    if (changes.is_active(fdds::StatusMask::requested_incompatible_qos())) {
      fdds::RequestedIncompatibleQosStatus s;
      reader->get_requested_incompatible_qos_status(s);
      incompatible = incompatible_base + s.total_count;
      if (handlers.on_incompatible_qos) handlers.on_incompatible_qos(incompatible, policy_name(s.last_policy_id));
    }
    bool full = false;
    if (changes.is_active(fdds::StatusMask::sample_rejected()) || changes.is_active(fdds::StatusMask::sample_lost())) {
      fdds::SampleRejectedStatus r;
      reader->get_sample_rejected_status(r);
      fdds::SampleLostStatus l;
      reader->get_sample_lost_status(l);
      refused = refused_base + r.total_count;
      lost = lost_base + static_cast<std::uint32_t>(std::max(0, l.total_count));
      full = r.last_reason == fdds::REJECTED_BY_INSTANCES_LIMIT;
      const char* what = r.last_reason == fdds::REJECTED_BY_INSTANCES_LIMIT ? "refused: instance limit"
                         : r.last_reason == fdds::REJECTED_BY_SAMPLES_LIMIT ? "refused: sample limit"
                         : r.last_reason == fdds::REJECTED_BY_SAMPLES_PER_INSTANCE_LIMIT ? "refused: samples per instance"
                                                                                         : "lost";
      if (handlers.on_refused) handlers.on_refused(refused, lost, what);
    }
    if (changes.is_active(fdds::StatusMask::data_available())) take_all(reader);
    if (recycle_when_full && !retiring && (full || ids.size() >= recycle_at)) {
      recycle(waitset, full ? "refused a sample" : "nearly full");
    }
  }
}

template <class Message>
bool Reader<Message>::Impl::create_reader() {
  // No listener: every status is served by the WaitSet thread.
  reader = subscriber->create_datareader(topic, qos, nullptr, fdds::StatusMask::none());
  if (reader == nullptr) return false;
  reader->get_statuscondition().set_enabled_statuses(
      fdds::StatusMask::data_available() << fdds::StatusMask::liveliness_changed()
      << fdds::StatusMask::requested_deadline_missed() << fdds::StatusMask::subscription_matched()
      << fdds::StatusMask::sample_rejected() << fdds::StatusMask::sample_lost()
      << fdds::StatusMask::requested_incompatible_qos());
  return true;
}

template <class Message>
void Reader<Message>::Impl::recycle(fdds::WaitSet& waitset, const char* why) {
  // Make before break: the new reader is created first and the old one is still taken from
  // until the new one has matched every writer the old one had (or kRetireAfter_s): the
  // writers discover a new reader through discovery, which took over a second under a
  // flood, and meanwhile every source would be silent.
  fdds::DataReader* old = reader;
  const int writers = matched.load();
  waitset.detach_condition(old->get_statuscondition());
  refused_base = refused;
  lost_base = lost;
  incompatible_base = incompatible;
  const std::size_t held = ids.size();
  ids.clear();
  qos.durability().kind = fdds::VOLATILE_DURABILITY_QOS;
  if (!create_reader()) {
    reader = old;  // keep the full one: better than none
    waitset.attach_condition(reader->get_statuscondition());
    if (handlers.on_refused) handlers.on_refused(refused, lost, "reader could not be recreated");
    return;
  }
  matched = 0;
  waitset.attach_condition(reader->get_statuscondition());
  retiring = Retiring{old, std::chrono::steady_clock::now() + std::chrono::duration_cast<std::chrono::nanoseconds>(
                                                                   std::chrono::duration<double>(kRetireAfter_s)),
                      writers};
  if (handlers.on_refused) {
    handlers.on_refused(refused, lost, std::string("reader recreated (") + why + ", " + std::to_string(held) + " instances)");
  }
}

template <class Message>
void Reader<Message>::Impl::serve_retiring() {
  take_all(retiring->reader, kDrainBatches);
  if (matched.load() < retiring->writers && std::chrono::steady_clock::now() < retiring->until) return;
  subscriber->delete_datareader(retiring->reader);
  retiring.reset();
}

template <class Message>
void Reader<Message>::Impl::take_all(fdds::DataReader* from, int max_batches) {
  using T = Traits<Message>;
  // Taken in loaned batches: each take_next_sample call walks the history's instances from
  // the first, so one at a time it is quadratic in the instances held, and a flood of ids
  // (issue 22) held up every source's samples for seconds behind it.
  constexpr std::int32_t kBatch = 256;
  fdds::LoanableSequence<typename T::Idl> samples;
  fdds::SampleInfoSeq infos;
  // A reader to recreate stops taking at once (recycle_when_full).
  const auto must_recycle = [this] { return recycle_when_full && ids.size() >= recycle_at; };
  for (int batch = 0; (max_batches > 0 ? batch < max_batches : !must_recycle()) &&
                      from->take(samples, infos, kBatch) == ReturnCode_t::RETCODE_OK;
       ++batch) {
    for (fdds::LoanableCollection::size_type i = 0; i < infos.length(); ++i) {
      const fdds::SampleInfo& info = infos[i];
      if (info.valid_data) {
        if (T::keyed) ids[info.instance_handle] = T::id_of(samples[i]);
        if (handlers.on_sample) {
          Message m = from_idl(samples[i]);
          stamp_writer(m, writer_id(info.publication_handle));
          handlers.on_sample(std::move(m));
        }
      } else if (info.instance_state == fdds::NOT_ALIVE_NO_WRITERS_INSTANCE_STATE) {
        // Its writers left (Fast DDS frees the instance).
        const auto it = instance_gone(info.instance_handle);
        if (it != ids.end()) ids.erase(it);
      } else if (info.instance_state == fdds::NOT_ALIVE_DISPOSED_INSTANCE_STATE) {
        const auto it = instance_gone(info.instance_handle);
        if (it == ids.end()) continue;
        const std::string id = it->second;
        ids.erase(it);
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
  impl_->qos = rq;
  impl_->recycle_when_full = qos.recycle_when_full && T::keyed && rq.resource_limits().max_instances > 0;
  impl_->recycle_at = static_cast<std::size_t>(std::max(1, rq.resource_limits().max_instances / 2));
  if (!impl_->create_reader()) {
    d.participant->delete_subscriber(impl_->subscriber);
    throw std::runtime_error("dds: cannot create a reader on '" + topic + "' with profile '" + qos.profile + "'");
  }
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
  return impl_->matched.load();
}

template <class Message>
std::vector<std::string> Reader<Message>::data_representations() const {
  return representation_names(impl_->qos.type_consistency().representation.m_value);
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
