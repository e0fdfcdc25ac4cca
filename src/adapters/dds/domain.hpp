#pragma once
/// @file domain.hpp
/// @brief One DDS domain participant (RAII): loads the QoS profile file explicitly, creates
/// the participant from its profile, and owns the topics and registered types its
/// endpoints share. Endpoints (endpoints.hpp) hold a reference to it and must be destroyed
/// first. No Fast DDS type appears here, so the service and the tools include it freely.
#include <memory>
#include <string>

namespace tma::dds {

struct DomainSettings {
  int domain_id = 0;             ///< 0..232; each test of the suite uses its own
  std::string qos_file;          ///< XML profiles (config/service/qos.xml); required
  std::string participant_profile = "tma_participant";
  std::string participant_name;  ///< shown by discovery tools; empty keeps the profile's
};

class Domain {
 public:
  /// Throws std::runtime_error naming the file or profile when the XML file cannot be
  /// loaded, a profile is missing or the participant cannot be created. (Fast DDS only logs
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
