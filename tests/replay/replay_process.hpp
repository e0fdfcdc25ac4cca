#pragma once
/// @file replay_process.hpp
/// @brief Test helper: tma-replay on the SFO day (50 km TMA, 28L and 1R, the frame of
/// config/airports/ksfo.yaml) as a real process on a test's own domain.
#include <algorithm>
#include <memory>
#include <regex>
#include <string>
#include <vector>

#include "adapters/dds/domain.hpp"
#include "child_process.hpp"

namespace tma::testing {

inline std::string shared_data(const std::string& rel) { return std::string(TMA_SHARED_DATA_DIR) + "/" + rel; }
inline std::string source_file(const std::string& rel) { return std::string(TMA_SOURCE_DIR) + "/" + rel; }

/// The SFO day's busiest hour (67 flights in the 50 km TMA, up to 14 at once).
constexpr double kBusyHourStartS = 1583168400.0;  // 2020-03-02T17:00:00Z

/// Options in `extra` replace the defaults of the same name.

/// A participant of a test's own on the project's QoS profiles.
inline std::unique_ptr<dds::Domain> test_domain(int domain, const std::string& name) {
  dds::DomainSettings s;
  s.domain_id = domain;
  s.qos_file = source_file("config/service/qos.xml");
  s.participant_name = name;
  return std::make_unique<dds::Domain>(s);
}

inline std::unique_ptr<ChildProcess> start_replay(int domain, double from_s, double to_s, double rate,
                                                  const std::string& log, std::vector<std::string> extra = {}) {
  std::vector<std::string> args{TMA_REPLAY_EXE, "--data", shared_data("sfo-swim-2020-03-02"), "--airport", "KSFO",
                                "--runways", shared_data("airports/ourairports-runways.csv"), "--arrival-runway",
                                "28L", "--departure-runway", "1R", "--radius-km", "50", "--from",
                                std::to_string(from_s), "--to", std::to_string(to_s), "--rate", std::to_string(rate),
                                "--domain", std::to_string(domain), "--qos", source_file("config/service/qos.xml"),
                                "--quiet"};
  // An extra option given here replaces its default above (CLI11 refuses an option twice).
  for (std::size_t i = 0; i < extra.size(); ++i) {
    const auto at = std::find(args.begin(), args.end(), extra[i]);
    const bool with_value = i + 1 < extra.size() && extra[i + 1].rfind("--", 0) != 0;
    if (at != args.end() && with_value && at + 1 != args.end()) {
      *(at + 1) = extra[++i];
      continue;
    }
    args.push_back(extra[i]);
  }
  return std::make_unique<ChildProcess>(args, ::testing::TempDir() + log + ".log");
}

/// The numbers of the replay's "published: S of P samples (F refused) in N frames, G flights,
/// D disposed" summary line; empty when the line is missing.
inline std::vector<int> published_counts(const std::string& output) {
  std::smatch m;
  const std::regex line(R"(published: (\d+) of (\d+) samples \((\d+) refused\) in (\d+) frames, (\d+) flights, (\d+) disposed)");
  if (!std::regex_search(output, m, line)) return {};
  std::vector<int> v;
  for (std::size_t i = 1; i < m.size(); ++i) v.push_back(std::stoi(m[i].str()));
  return v;
}

}  // namespace tma::testing
