#include "replay_feed.hpp"

namespace tma::tools {

ReplayFeed::ReplayFeed(const FeedSettings& s) {
  dds::DomainSettings ds;
  ds.domain_id = s.domain;
  ds.qos_file = s.qos_file;
  ds.participant_profile = dds::participant_profile_for_network(s.network);
  ds.participant_name = "tma-replay";
  if (!s.security_dir.empty()) ds.security = dds::security_files(s.security_dir, "source");
  domain_ = std::make_unique<dds::Domain>(ds);
  states_ = std::make_unique<dds::Writer<dds::StateMessage>>(*domain_, s.states_topic,
                                                             dds::EndpointQos{"tma_states_writer", s.deadline_s});
}

ReplayFeed::~ReplayFeed() {
  states_.reset();
  domain_.reset();
}

} // namespace tma::tools
