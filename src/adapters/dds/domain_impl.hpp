#pragma once
/// @file domain_impl.hpp
/// @brief Fast DDS side of a Domain (private to src/adapters/dds): the participant, its
/// topics and types, and the QoS file they take profiles from.
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>

#include <fastdds/dds/core/policy/QosPolicies.hpp>
#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantListener.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>

#include "domain.hpp"

namespace tma::dds {

/// What a remote writer offers, as discovery announced it.
struct OfferedQos {
  std::string topic;
  eprosima::fastdds::dds::ReliabilityQosPolicyKind reliability = eprosima::fastdds::dds::BEST_EFFORT_RELIABILITY_QOS;
  eprosima::fastdds::dds::DurabilityQosPolicyKind durability = eprosima::fastdds::dds::VOLATILE_DURABILITY_QOS;
  eprosima::fastdds::dds::LivelinessQosPolicyKind liveliness = eprosima::fastdds::dds::AUTOMATIC_LIVELINESS_QOS;
  eprosima::fastrtps::Duration_t lease;
  eprosima::fastrtps::Duration_t deadline;
};

/// Every writer the participant discovers, by its GUID as a sample's publication handle:
/// the lenient states reader (endpoints.cpp) asks it what a writer offers. Fast DDS 2.9 has
/// neither DataReader::get_matched_publications nor get_matched_publication_data (both
/// return RETCODE_UNSUPPORTED), so discovery's own callback is the only place to learn it.
class WriterRegistry : public eprosima::fastdds::dds::DomainParticipantListener {
 public:
  void on_publisher_discovery(eprosima::fastdds::dds::DomainParticipant*,
                              eprosima::fastrtps::rtps::WriterDiscoveryInfo&& info) override;
  std::optional<OfferedQos> find(const eprosima::fastrtps::rtps::InstanceHandle_t& writer) const;

 private:
  mutable std::mutex mutex_;
  std::map<eprosima::fastrtps::rtps::InstanceHandle_t, OfferedQos> writers_;
};

struct Domain::Impl {
  /// Before the participant, which calls it from discovery's thread until it is deleted.
  std::unique_ptr<WriterRegistry> writers = std::make_unique<WriterRegistry>();
  eprosima::fastdds::dds::DomainParticipant* participant = nullptr;
  std::string qos_file;
  std::mutex mutex;  ///< endpoints may be created from several threads
  std::map<std::string, eprosima::fastdds::dds::Topic*> topics;

  /// The topic of this name and type, created (and the type registered) on first use.
  /// Throws std::runtime_error when the name is taken by another type.
  eprosima::fastdds::dds::Topic* topic(const std::string& name, eprosima::fastdds::dds::TypeSupport type);
};

} // namespace tma::dds
