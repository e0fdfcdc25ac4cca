#pragma once
/// @file domain.hpp
/// @brief One DDS domain participant (RAII): loads the QoS profile file explicitly, creates
/// the participant from its profile, and owns the topics and registered types its
/// endpoints share. Endpoints (endpoints.hpp) hold a reference to it and must be destroyed
/// first. No Fast DDS type appears here, so the service and the tools include it freely.
#include <memory>
#include <string>

#include "security.hpp"

namespace tma::dds {

struct DomainSettings {
  int domain_id = 0;             ///< 0..232; each test of the suite uses its own
  std::string qos_file;          ///< XML profiles (config/service/qos.xml); required
  std::string participant_profile = "tma_participant";
  std::string participant_name;  ///< shown by discovery tools; empty keeps the profile's
  /// DDS-Security: empty (the default) leaves the domain open; else the participant
  /// authenticates with these files, and its endpoints are checked against its permissions
  /// (a topic, writer or reader they do not grant fails to be created).
  SecurityFiles security;
};

/// The deployments a setting chooses between (dds.network in the service's YAML, --network
/// of the tools), and the participant profile of config/service/qos.xml each one uses:
/// "loopback" (tma_participant_loopback: UDPv4 on 127.0.0.1 only, what a client restricted
/// to the loopback interface can discover) and "host" (tma_participant: UDPv4 unicast and
/// multicast discovery on the host's interfaces).
inline const char* const kNetworks[] = {"loopback", "host"};
/// The participant profile of `network`; throws std::invalid_argument naming the allowed values.
std::string participant_profile_for_network(const std::string& network);

class Domain {
 public:
  /// Throws std::runtime_error naming the file or profile when the XML file cannot be
  /// loaded, a profile is missing, a security file is missing or the participant cannot be
  /// created (with security: a certificate, key or signed document Fast DDS refused). (Fast DDS only logs
  /// a bad XML file; we check its return codes.)
  explicit Domain(const DomainSettings& settings);
  /// Deletes the participant's contained entities, then the participant.
  ~Domain();
  Domain(const Domain&) = delete;
  Domain& operator=(const Domain&) = delete;

  const DomainSettings& settings() const { return settings_; }

  struct Impl;
  /// For endpoints.cpp only (the Fast DDS side).
  Impl& impl() { return *impl_; }

 private:
  DomainSettings settings_;
  std::unique_ptr<Impl> impl_;
};

} // namespace tma::dds
