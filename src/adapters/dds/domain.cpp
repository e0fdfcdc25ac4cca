#include "domain.hpp"

#include <filesystem>
#include <regex>
#include <stdexcept>

#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/domain/qos/DomainParticipantQos.hpp>
#include <fastdds/dds/log/Log.hpp>
#include <fastdds/rtps/builtin/data/WriterProxyData.h>
#include <fastdds/rtps/writer/WriterDiscoveryInfo.h>

#include "domain_impl.hpp"

namespace tma::dds {

namespace fdds = eprosima::fastdds::dds;
using eprosima::fastrtps::types::ReturnCode_t;

namespace {

/// Fast DDS 2.9 logs "Could not set (the) next deadline in the history" as an error when a
/// deadline timer fires for an instance that was just disposed and unregistered (an aircraft
/// that landed): bookkeeping noise, no sample is lost (tests/service checks every advisory).
/// The filter keeps every other message. Process-wide; setting it again is harmless.
void filter_deadline_bookkeeping_noise() {
  fdds::Log::SetErrorStringFilter(std::regex("^(?!Could not set (the )?next deadline in the history)"));
}

/// "file://" and the absolute path: Fast DDS 2.9's plugins take "file://" + the path and
/// refuse "file:" alone ("Unsupported URI format", PKIDH.cpp, seen).
std::string file_uri(const std::string& path) {
  return "file://" + std::filesystem::absolute(path).lexically_normal().string();
}

/// The DDS-Security properties of Fast DDS 2.9 (docs "Security": PKI-DH, Access-Permissions,
/// AES-GCM-GMAC) on the participant's PropertyPolicy. Throws naming a missing file: Fast DDS
/// itself would only log it and fail to create the participant.
void apply_security(const SecurityFiles& f, fdds::DomainParticipantQos& qos) {
  const std::string missing = first_missing_security_file(f);
  if (!missing.empty()) {
    throw std::runtime_error("dds security: " + missing +
                             ": missing or unreadable (make the material with scripts/dds-security.sh DIR)");
  }
  auto& props = qos.properties().properties();
  auto set = [&props](const std::string& name, const std::string& value) { props.emplace_back(name, value); };
  set("dds.sec.auth.plugin", "builtin.PKI-DH");
  set("dds.sec.auth.builtin.PKI-DH.identity_ca", file_uri(f.identity_ca));
  set("dds.sec.auth.builtin.PKI-DH.identity_certificate", file_uri(f.certificate));
  set("dds.sec.auth.builtin.PKI-DH.private_key", file_uri(f.private_key));
  set("dds.sec.access.plugin", "builtin.Access-Permissions");
  set("dds.sec.access.builtin.Access-Permissions.permissions_ca", file_uri(f.permissions_ca));
  set("dds.sec.access.builtin.Access-Permissions.governance", file_uri(f.governance));
  set("dds.sec.access.builtin.Access-Permissions.permissions", file_uri(f.permissions));
  set("dds.sec.crypto.plugin", "builtin.AES-GCM-GMAC");
}

}  // namespace

std::string participant_profile_for_network(const std::string& network) {
  if (network == "loopback") return "tma_participant_loopback";
  if (network == "host") return "tma_participant";
  throw std::invalid_argument("dds network '" + network + "': allowed are loopback, host");
}

Domain::Domain(const DomainSettings& settings) : settings_(settings), impl_(std::make_unique<Impl>()) {
  if (settings.domain_id < 0 || settings.domain_id > 232) {
    throw std::runtime_error("dds: domain id " + std::to_string(settings.domain_id) + " outside 0..232");
  }
  if (settings.qos_file.empty()) throw std::runtime_error("dds: no QoS profile file given");
  filter_deadline_bookkeeping_noise();
  fdds::DomainParticipantFactory* factory = fdds::DomainParticipantFactory::get_instance();
  // Loaded explicitly: Fast DDS 2.9 applies XML defaults only after load_profiles() and
  // merely logs a bad file, so a typo would silently leave every default in place.
  if (factory->load_XML_profiles_file(settings.qos_file) != ReturnCode_t::RETCODE_OK) {
    throw std::runtime_error(settings.qos_file + ": cannot load the DDS QoS profiles (missing file or bad XML)");
  }
  fdds::DomainParticipantQos qos;
  if (factory->get_participant_qos_from_profile(settings.participant_profile, qos) != ReturnCode_t::RETCODE_OK) {
    throw std::runtime_error(settings.qos_file + ": no participant profile '" + settings.participant_profile + "'");
  }
  if (!settings.participant_name.empty()) qos.name(settings.participant_name);
  if (settings.security.enabled()) apply_security(settings.security, qos);
  impl_->qos_file = settings.qos_file;
  // The listener takes discovery's callbacks only (no status: StatusMask::none(), so every
  // endpoint's statuses stay with its own WaitSet).
  impl_->participant = factory->create_participant(static_cast<fdds::DomainId_t>(settings.domain_id), qos,
                                                   impl_->writers.get(), fdds::StatusMask::none());
  if (impl_->participant == nullptr) {
    throw std::runtime_error("dds: cannot create a participant on domain " + std::to_string(settings.domain_id) +
                             " with profile '" + settings.participant_profile + "'" +
                             (settings.security.enabled()
                                  ? " and DDS-Security (certificate " + settings.security.certificate +
                                        ": Fast DDS refused the identity, governance or permissions; its log says why)"
                                  : std::string()));
  }
}

Domain::~Domain() {
  if (impl_->participant == nullptr) return;
  impl_->participant->delete_contained_entities();
  fdds::DomainParticipantFactory::get_instance()->delete_participant(impl_->participant);
}

void WriterRegistry::on_publisher_discovery(fdds::DomainParticipant*, eprosima::fastrtps::rtps::WriterDiscoveryInfo&& info) {
  using Info = eprosima::fastrtps::rtps::WriterDiscoveryInfo;
  const eprosima::fastrtps::rtps::InstanceHandle_t handle(info.info.guid());
  std::lock_guard<std::mutex> lock(mutex_);
  if (info.status == Info::REMOVED_WRITER) {
    writers_.erase(handle);
    return;
  }
  const auto& q = info.info.m_qos;
  OfferedQos o;
  o.topic = info.info.topicName().to_string();
  o.reliability = q.m_reliability.kind;
  o.durability = q.m_durability.kind;
  o.liveliness = q.m_liveliness.kind;
  o.lease = q.m_liveliness.lease_duration;
  o.deadline = q.m_deadline.period;
  writers_[handle] = o;
}

std::optional<OfferedQos> WriterRegistry::find(const eprosima::fastrtps::rtps::InstanceHandle_t& writer) const {
  std::lock_guard<std::mutex> lock(mutex_);
  const auto it = writers_.find(writer);
  if (it == writers_.end()) return std::nullopt;
  return it->second;
}

fdds::Topic* Domain::Impl::topic(const std::string& name, fdds::TypeSupport type) {
  std::lock_guard<std::mutex> lock(mutex);
  const auto it = topics.find(name);
  if (it != topics.end()) {
    if (it->second->get_type_name() != type.get_type_name()) {
      throw std::runtime_error("dds: topic '" + name + "' already has type " + it->second->get_type_name());
    }
    return it->second;
  }
  // Registering a type twice under the same name is accepted by Fast DDS.
  if (type.register_type(participant) != ReturnCode_t::RETCODE_OK) {
    throw std::runtime_error("dds: cannot register type " + type.get_type_name());
  }
  fdds::Topic* t = participant->create_topic(name, type.get_type_name(), fdds::TOPIC_QOS_DEFAULT);
  if (t == nullptr) throw std::runtime_error("dds: cannot create topic '" + name + "'");
  topics.emplace(name, t);
  return t;
}

} // namespace tma::dds
