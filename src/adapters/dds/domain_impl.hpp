#pragma once
/// @file domain_impl.hpp
/// @brief Fast DDS side of a Domain (private to src/adapters/dds): the participant, its
/// topics and types, and the QoS file they take profiles from.
#include <map>
#include <mutex>
#include <string>

#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>

#include "domain.hpp"

namespace tma::dds {

struct Domain::Impl {
  eprosima::fastdds::dds::DomainParticipant* participant = nullptr;
  std::string qos_file;
  std::mutex mutex;  ///< endpoints may be created from several threads
  std::map<std::string, eprosima::fastdds::dds::Topic*> topics;

  /// The topic of this name and type, created (and the type registered) on first use.
  /// Throws std::runtime_error when the name is taken by another type.
  eprosima::fastdds::dds::Topic* topic(const std::string& name, eprosima::fastdds::dds::TypeSupport type);
};

} // namespace tma::dds
