// Real Fast DDS endpoints on loopback (own domain ids 111-114): samples flow in core terms,
// disposal and liveliness are reported, bounds are checked before write(), and QoS file
// errors name the file and profile.
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <vector>
#include <cmath>
#include <string>
#include <thread>

#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/publisher/qos/DataWriterQos.hpp>
#include <fastdds/dds/topic/Topic.hpp>

#include "adapters/dds/endpoints.hpp"
#include "adapters/dds/incompatible_readers.hpp"
#include "adapters/dds/state_conversion.hpp"
#include "inbox.hpp"
#include "tma_idl/aircraft_statePubSubTypes.h"

namespace tma::dds {
namespace {

using namespace std::chrono_literals;
using testing::Inbox;

std::string qos_file() { return std::string(TMA_SOURCE_DIR) + "/config/service/qos.xml"; }

DomainSettings domain(int id) {
  DomainSettings s;
  s.domain_id = id;
  s.qos_file = qos_file();
  return s;
}

StateMessage state(const std::string& id, double t) {
  StateMessage m;
  m.id = id;
  m.callsign = id;
  m.icao_type = "A320";
  m.time_s = t;
  m.state = AircraftState{1000.0f, 2000.0f, 3000.0f, 120.0f, 1.0f, 60000.0f};
  return m;
}

TEST(DdsEndpoints, QosFileErrorsNameTheFileAndProfile) {
  DomainSettings bad = domain(111);
  bad.qos_file = "/nonexistent/qos.xml";
  try {
    Domain d(bad);
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/qos.xml"), std::string::npos) << e.what();
  }
  Domain d(domain(111));
  try {
    Writer<StateMessage> w(d, "tma/test/states", EndpointQos{"no_such_profile", std::nullopt});
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("no_such_profile"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("qos.xml"), std::string::npos) << e.what();
  }
}

TEST(DdsEndpoints, StatesFlowInCoreTermsAndDisposalIsReported) {
  Domain d(domain(112));
  Inbox<StateMessage> got;
  Inbox<std::string> gone;
  ReaderHandlers<StateMessage> h;
  h.on_sample = [&](StateMessage&& m) { got.push(std::move(m)); };
  h.on_disposed = [&](const std::string& id) { gone.push(id); };
  Reader<StateMessage> reader(d, "tma/test/states", EndpointQos{"tma_states_reader", 1.0}, h);
  Writer<StateMessage> writer(d, "tma/test/states", EndpointQos{"tma_states_writer", 1.0});
  ASSERT_TRUE(writer.wait_for_readers(1, 5s));
  ASSERT_TRUE(reader.wait_for_writers(1, 5s));
  for (int k = 0; k < 3; ++k) ASSERT_TRUE(writer.write(state("AC" + std::to_string(k), 10.0 * k)).ok);
  ASSERT_TRUE(got.wait_for_count(3, 5s));
  // Across instances a reader does not keep the write order (hence the frames' id lists).
  std::vector<StateMessage> v = got.items();
  std::sort(v.begin(), v.end(), [](const StateMessage& a, const StateMessage& b) { return a.id < b.id; });
  EXPECT_EQ(v[0].id, "AC0");
  EXPECT_EQ(v[2].time_s, 20.0);
  EXPECT_EQ(v[1].state.z_m, 3000.0f);
  ASSERT_TRUE(writer.dispose("AC1").ok);
  ASSERT_TRUE(gone.wait_for_count(1, 5s));
  EXPECT_EQ(gone.items()[0], "AC1");
}

/// The AircraftState type as a broken or hostile participant sends it: a sample serialized
/// as usual, then its payload's encapsulation header overwritten (found by scripts/fuzz.sh:
/// fastddsgen's deserialize lets Fast CDR's BadParamException out).
class CorruptingStateType : public tma_idl::AircraftStatePubSubType {
 public:
  bool serialize(void* data, eprosima::fastrtps::rtps::SerializedPayload_t* payload) override {
    if (!tma_idl::AircraftStatePubSubType::serialize(data, payload)) return false;
    payload->data[0] = 0x7f;  // no CDR encapsulation starts so
    return true;
  }
};

// A sample whose bytes are not CDR, from another participant, comes out with an empty id
// (the service's validation rejects and counts it as malformed); the reader, and so the
// service, goes on with every other sample (issue 22: a bad source must
// never stop the advice for the traffic). Before, the exception from the generated type
// went out of DataReader::take into the reader's thread and terminated the process.
TEST(DdsEndpoints, ASampleThatIsNotCdrIsDroppedAndTheReaderGoesOn) {
  namespace fdds = eprosima::fastdds::dds;
  const int id = 114;
  Domain d(domain(id));
  Inbox<StateMessage> got;
  ReaderHandlers<StateMessage> h;
  h.on_sample = [&](StateMessage&& m) { got.push(std::move(m)); };
  Reader<StateMessage> reader(d, "tma/test/corrupt", EndpointQos{"tma_states_reader", 1.0}, h);

  fdds::DomainParticipantFactory* factory = fdds::DomainParticipantFactory::get_instance();
  ASSERT_EQ(factory->load_XML_profiles_file(qos_file()), ReturnCode_t::RETCODE_OK);
  fdds::DomainParticipant* other = factory->create_participant_with_profile(id, "tma_participant");
  ASSERT_NE(other, nullptr);
  fdds::TypeSupport type(new CorruptingStateType());
  ASSERT_EQ(type.register_type(other), ReturnCode_t::RETCODE_OK);
  fdds::Topic* topic = other->create_topic("tma/test/corrupt", type.get_type_name(), fdds::TOPIC_QOS_DEFAULT);
  fdds::Publisher* publisher = other->create_publisher(fdds::PUBLISHER_QOS_DEFAULT);
  ASSERT_NE(topic, nullptr);
  ASSERT_NE(publisher, nullptr);
  fdds::DataWriterQos q;
  ASSERT_EQ(publisher->get_datawriter_qos_from_profile("tma_states_writer", q), ReturnCode_t::RETCODE_OK);
  q.data_sharing().off();
  q.deadline().period = eprosima::fastrtps::Duration_t(1.0);
  fdds::DataWriter* corrupt = publisher->create_datawriter(topic, q);
  ASSERT_NE(corrupt, nullptr);
  ASSERT_TRUE(reader.wait_for_writers(1, 5s));
  fdds::PublicationMatchedStatus matched;
  for (int i = 0; i < 500 && (corrupt->get_publication_matched_status(matched), matched.current_count < 1); ++i) {
    std::this_thread::sleep_for(10ms);
  }
  ASSERT_EQ(matched.current_count, 1) << "the corrupting writer never matched the reader";
  tma_idl::AircraftState bad = to_idl(state("BAD1", 10.0));
  ASSERT_TRUE(corrupt->write(&bad));
  ASSERT_EQ(corrupt->wait_for_acknowledgments(eprosima::fastrtps::Duration_t(5.0)), ReturnCode_t::RETCODE_OK);
  std::this_thread::sleep_for(200ms);  // the reader's thread has taken it (or tried to)

  Writer<StateMessage> writer(d, "tma/test/corrupt", EndpointQos{"tma_states_writer", 1.0});
  ASSERT_TRUE(writer.wait_for_readers(1, 5s));
  ASSERT_TRUE(reader.wait_for_writers(2, 5s));
  ASSERT_TRUE(writer.write(state("GOOD1", 20.0)).ok);
  ASSERT_TRUE(got.wait_for_count(1, 5s)) << "the good sample after the corrupt one never arrived";
  // The corrupt one surfaces, if at all, with an empty id (the service rejects it as
  // malformed and counts it), never as another aircraft's sample.
  bool good = false;
  for (const StateMessage& m : got.items()) {
    good |= m.id == "GOOD1";
    if (m.id != "GOOD1") {
      EXPECT_EQ(m.id, "") << "a corrupt sample passed for an aircraft";
    }
  }
  if (!good) {
    ASSERT_TRUE(got.wait_for_count(2, 5s));
    EXPECT_EQ(got.items()[1].id, "GOOD1");
  }
  publisher->delete_datawriter(corrupt);
  other->delete_publisher(publisher);
  other->delete_topic(topic);
  factory->delete_participant(other);
}

TEST(DdsEndpoints, OversizedAdvisoryIsRefusedBeforeWrite) {
  Domain d(domain(113));
  Writer<AdvisoryMessage> writer(d, "tma/test/advisories", EndpointQos{"tma_advisories_writer", std::nullopt});
  AdvisoryMessage a;
  a.id = "ARR01";
  a.trajectory.resize(33);
  const WriteResult r = writer.write(a);
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.error.find("trajectory has 33 elements"), std::string::npos) << r.error;
  a.trajectory.resize(6);
  EXPECT_TRUE(writer.write(a).ok);
}

TEST(DdsEndpoints, ReaderSeesAWriterGoAway) {
  Domain display(domain(114));
  Inbox<int> alive;
  ReaderHandlers<StatusMessage> h;
  h.on_liveliness = [&](int n) { alive.push(n); };
  Reader<StatusMessage> reader(display, "tma/test/status", EndpointQos{"tma_status_reader", std::nullopt}, h);
  {
    Domain service(domain(114));
    Writer<StatusMessage> writer(service, "tma/test/status", EndpointQos{"tma_status_writer", std::nullopt});
    ASSERT_TRUE(writer.wait_for_readers(1, 5s));
    StatusMessage s;
    s.service = "test";
    ASSERT_TRUE(writer.write(s).ok);
    ASSERT_TRUE(alive.wait_until([](const std::vector<int>& v) { return !v.empty() && v.back() == 1; }, 5s));
  }
  EXPECT_TRUE(alive.wait_until([](const std::vector<int>& v) { return !v.empty() && v.back() == 0; }, 5s));
}

// A reader that requests a shorter Deadline than the writer offers never matches: both sides
// say so (issue 17), the writer when polled (a source checks each step) and once per reader.
TEST(DdsEndpoints, AWriterSeesAReaderItCannotServeAndSaysSoOnce) {
  Domain d(domain(116));
  Inbox<std::string> reader_side;
  ReaderHandlers<StateMessage> h;
  h.on_incompatible_qos = [&](std::uint32_t, const std::string& policy) { reader_side.push(policy); };
  Writer<StateMessage> writer(d, "tma/test/strict", EndpointQos{"tma_states_writer", 1.0});
  Reader<StateMessage> reader(d, "tma/test/strict", EndpointQos{"tma_states_reader", 0.5}, h);
  const auto until = std::chrono::steady_clock::now() + 5s;
  while (writer.offered_incompatible_qos().total == 0 && std::chrono::steady_clock::now() < until) {
    std::this_thread::sleep_for(10ms);
  }
  const IncompatibleQos q = writer.offered_incompatible_qos();
  EXPECT_EQ(q.total, 1u);
  EXPECT_EQ(q.last_policy, "DEADLINE");
  EXPECT_EQ(writer.matched_readers(), 0);
  ASSERT_TRUE(reader_side.wait_for_count(1, 5s));
  EXPECT_EQ(reader_side.items().front(), "DEADLINE");
  std::uint32_t seen = 0;
  const std::string news = incompatible_readers_news(q, seen, "states writer");
  EXPECT_NE(news.find("states writer: a reader requests QoS this writer cannot offer (DEADLINE; 1 such reader"),
            std::string::npos)
      << news;
  EXPECT_EQ(incompatible_readers_news(q, seen, "states writer"), "");  // once
  // A compatible pair matches and reports nothing.
  Writer<StateMessage> easy(d, "tma/test/easy", EndpointQos{"tma_states_writer", 0.5});
  Reader<StateMessage> wants(d, "tma/test/easy", EndpointQos{"tma_states_reader", 1.0}, ReaderHandlers<StateMessage>{});
  ASSERT_TRUE(easy.wait_for_readers(1, 5s));
  EXPECT_EQ(easy.offered_incompatible_qos().total, 0u);
}

// Every endpoint declares XCDR1, and only XCDR1 (issue 17; endpoints.cpp says why not XCDR2),
// on every topic, writers and readers alike, whatever its profile.
TEST(DdsEndpoints, EveryEndpointDeclaresXcdr1Only) {
  Domain d(domain(180));
  const std::vector<std::string> xcdr1{"XCDR1"};
  Writer<StateMessage> states_w(d, "tma/test/rep_states", EndpointQos{"tma_states_writer", 1.0});
  Reader<StateMessage> states_r(d, "tma/test/rep_states", EndpointQos{"tma_states_reader", 1.5}, {});
  Writer<AdvisoryMessage> adv_w(d, "tma/test/rep_adv", EndpointQos{"tma_advisories_writer", 1.0});
  Reader<AdvisoryMessage> adv_r(d, "tma/test/rep_adv", EndpointQos{"tma_advisories_recorder", std::nullopt}, {});
  Writer<StatusMessage> status_w(d, "tma/test/rep_status", EndpointQos{"tma_status_writer", std::nullopt});
  Reader<StatusMessage> status_r(d, "tma/test/rep_status", EndpointQos{"tma_status_reader", std::nullopt}, {});
  Writer<FrameMessage> frames_w(d, "tma/test/rep_frames", EndpointQos{"tma_frames_writer", std::nullopt});
  Reader<FrameMessage> frames_r(d, "tma/test/rep_frames", EndpointQos{"tma_frames_reader", std::nullopt}, {});
  EXPECT_EQ(states_w.data_representations(), xcdr1);
  EXPECT_EQ(states_r.data_representations(), xcdr1);
  EXPECT_EQ(adv_w.data_representations(), xcdr1);
  EXPECT_EQ(adv_r.data_representations(), xcdr1);
  EXPECT_EQ(status_w.data_representations(), xcdr1);
  EXPECT_EQ(status_r.data_representations(), xcdr1);
  EXPECT_EQ(frames_w.data_representations(), xcdr1);
  EXPECT_EQ(frames_r.data_representations(), xcdr1);
}

// A lenient states reader (issue 17) hears a writer with a vendor's default QoS (VOLATILE,
// infinite lease, no Deadline), which its strict profile cannot match, says so once for that
// writer with what it offers against what is asked, and delivers each of its samples and its
// disposal exactly once; a strict writer's samples, which both readers get, are delivered
// once too (never twice, never counted as lenient).
TEST(DdsEndpoints, ALenientReaderHearsADefaultQosWriterOnceAndAStrictOneOnlyOnce) {
  namespace fdds = eprosima::fastdds::dds;
  const int id = 181;
  const std::string topic = "tma/test/lenient";
  Domain d(domain(id));
  Inbox<StateMessage> got;
  Inbox<std::string> gone;
  Inbox<std::string> lenient_news;
  std::atomic<std::uint32_t> incompatible{0};
  ReaderHandlers<StateMessage> h;
  h.on_sample = [&](StateMessage&& m) { got.push(std::move(m)); };
  h.on_disposed = [&](const std::string& i) { gone.push(i); };
  h.on_incompatible_qos = [&](std::uint32_t total, const std::string&) { incompatible = total; };
  h.on_lenient_writer = [&](const std::string& writer, std::uint32_t total, const std::string& why) {
    lenient_news.push(writer + "|" + std::to_string(total) + "|" + why);
  };
  EndpointQos rq{"tma_states_reader", 0.75};
  rq.recycle_when_full = true;
  rq.lenient = true;
  Reader<StateMessage> reader(d, topic, rq, h);
  Writer<StateMessage> strict(d, topic, EndpointQos{"tma_states_writer", 0.5});

  // Another participant's writer at Fast DDS's defaults made VOLATILE (a vendor's default:
  // RELIABLE, VOLATILE, AUTOMATIC with an infinite lease, no Deadline).
  fdds::DomainParticipantFactory* factory = fdds::DomainParticipantFactory::get_instance();
  ASSERT_EQ(factory->load_XML_profiles_file(qos_file()), ReturnCode_t::RETCODE_OK);
  fdds::DomainParticipant* other = factory->create_participant_with_profile(id, "tma_participant");
  ASSERT_NE(other, nullptr);
  fdds::TypeSupport type(new tma_idl::AircraftStatePubSubType());
  ASSERT_EQ(type.register_type(other), ReturnCode_t::RETCODE_OK);
  fdds::Topic* t = other->create_topic(topic, type.get_type_name(), fdds::TOPIC_QOS_DEFAULT);
  fdds::Publisher* publisher = other->create_publisher(fdds::PUBLISHER_QOS_DEFAULT);
  ASSERT_NE(t, nullptr);
  ASSERT_NE(publisher, nullptr);
  fdds::DataWriterQos q = fdds::DATAWRITER_QOS_DEFAULT;
  q.durability().kind = fdds::VOLATILE_DURABILITY_QOS;
  q.data_sharing().off();
  fdds::DataWriter* loose = publisher->create_datawriter(t, q);
  ASSERT_NE(loose, nullptr);

  // The strict writer matches both readers; the loose one the lenient reader only.
  ASSERT_TRUE(strict.wait_for_readers(2, 5s));
  fdds::PublicationMatchedStatus matched;
  for (int i = 0; i < 500 && (loose->get_publication_matched_status(matched), matched.current_count < 1); ++i) {
    std::this_thread::sleep_for(10ms);
  }
  ASSERT_EQ(matched.current_count, 1) << "the lenient reader never matched the default-QoS writer";
  EXPECT_EQ(reader.matched_writers(), 1);  // the strict reader: the strict writer only

  // One aircraft each per sample: both writers keep the last sample per aircraft only, so a
  // quick second sample of one aircraft may replace the first before it is sent.
  constexpr int kSamples = 5;
  for (int k = 0; k < kSamples; ++k) {
    ASSERT_TRUE(strict.write(state("STRICT" + std::to_string(k), 10.0)).ok);
    tma_idl::AircraftState s = to_idl(state("LOOSE" + std::to_string(k), 10.0));
    ASSERT_TRUE(loose->write(&s));
  }
  ASSERT_TRUE(got.wait_for_count(2 * kSamples, 5s));
  std::this_thread::sleep_for(300ms);  // any duplicate would have come by now
  int strict_n = 0, loose_n = 0;
  std::string strict_writer, loose_writer;
  for (const StateMessage& m : got.items()) {
    if (m.id.rfind("STRICT", 0) == 0) { ++strict_n; strict_writer = m.writer; }
    if (m.id.rfind("LOOSE", 0) == 0) { ++loose_n; loose_writer = m.writer; }
  }
  EXPECT_EQ(strict_n, kSamples);
  EXPECT_EQ(loose_n, kSamples);
  EXPECT_EQ(got.items().size(), static_cast<std::size_t>(2 * kSamples));
  EXPECT_NE(strict_writer, loose_writer);  // two sources for the picture

  ASSERT_EQ(lenient_news.items().size(), 1u) << "one lenient writer, told once";
  const std::string news = lenient_news.items().front();
  EXPECT_EQ(news.rfind(loose_writer + "|1|", 0), 0u) << news;
  EXPECT_NE(news.find("offered VOLATILE, asks TRANSIENT_LOCAL for late-joiner state"), std::string::npos) << news;
  EXPECT_NE(news.find("lease of infinite, asks AUTOMATIC with at most 1.000 s for liveliness"), std::string::npos) << news;
  EXPECT_NE(news.find("offered a Deadline of infinite, asks at most 0.750 s for deadline"), std::string::npos) << news;
  EXPECT_EQ(incompatible.load(), 1u);  // the strict reader still reports it

  // Disposals: each heard once.
  tma_idl::AircraftState key = to_idl(state("LOOSE1", 10.0));
  ASSERT_EQ(loose->dispose(&key, fdds::HANDLE_NIL), ReturnCode_t::RETCODE_OK);
  ASSERT_TRUE(strict.dispose("STRICT1").ok);
  ASSERT_TRUE(gone.wait_for_count(2, 5s));
  std::this_thread::sleep_for(300ms);
  const std::vector<std::string> gone_ids = gone.items();
  EXPECT_EQ(gone_ids.size(), 2u);
  EXPECT_EQ(std::count(gone_ids.begin(), gone_ids.end(), "LOOSE1"), 1);
  EXPECT_EQ(std::count(gone_ids.begin(), gone_ids.end(), "STRICT1"), 1);

  publisher->delete_datawriter(loose);
  other->delete_publisher(publisher);
  other->delete_topic(t);
  factory->delete_participant(other);
}

TEST(DdsEndpoints, ADaysTrafficDoesNotExhaustTheInstanceLimits) {
  // More aircraft than the profile's 1,000 instances pass one at a time, each disposed when
  // it leaves: writer and reader must both reclaim them (Fast DDS's default limit is 10).
  Domain d(domain(115));
  Inbox<std::string> got;
  ReaderHandlers<StateMessage> h;
  h.on_sample = [&](StateMessage&& m) { got.push(m.id); };
  Reader<StateMessage> reader(d, "tma/test/day", EndpointQos{"tma_states_reader", std::nullopt}, h);
  Writer<StateMessage> writer(d, "tma/test/day", EndpointQos{"tma_states_writer", std::nullopt});
  ASSERT_TRUE(writer.wait_for_readers(1, 5s));
  constexpr int kAircraft = 1500;
  for (int i = 0; i < kAircraft; ++i) {
    const std::string id = "AC" + std::to_string(i);
    const WriteResult w = writer.write(state(id, i));
    ASSERT_TRUE(w.ok) << id << ": " << w.error;
    ASSERT_TRUE(writer.dispose(id).ok) << id;
    if (i % 100 == 99) {
      ASSERT_TRUE(got.wait_for_count(static_cast<std::size_t>(i + 1), 10s)) << got.items().size();
    }
  }
  EXPECT_TRUE(got.wait_for_count(kAircraft, 10s)) << got.items().size();
}

}  // namespace
}  // namespace tma::dds
