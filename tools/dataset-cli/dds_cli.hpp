#pragma once
/// @file dds_cli.hpp
/// @brief The DDS options of a states source on the command line (tma-plant, tma-replay):
/// --qos, --network, --security.
#include <CLI/CLI.hpp>

#include <string>

namespace tma::tools {

/// Adds the three options to `app`, writing into the given settings.
inline void add_dds_source_options(CLI::App& app, std::string& qos_file, std::string& network,
                                   std::string& security_dir) {
  app.add_option("--qos", qos_file,
                 "QoS profile XML (default: config/service/qos.xml in the working folder or a folder above the "
                 "executable)")
      ->check(CLI::ExistingFile);
  app.add_option("--network", network,
                 "loopback: DDS on 127.0.0.1 only (the Quick start's); host: the host's interfaces, unicast and "
                 "multicast discovery (match the service's dds.network)")
      ->check(CLI::IsMember({"loopback", "host"}))
      ->capture_default_str();
  app.add_option("--security", security_dir,
                 "DDS-Security on, with the source role of this folder (made by scripts/dds-security.sh; the "
                 "service's dds.security must be on too)")
      ->check(CLI::ExistingDirectory);
}

} // namespace tma::tools
