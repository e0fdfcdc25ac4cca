#pragma once
/// @file security.hpp
/// @brief DDS-Security (OMG DDS-Security 1.1 as Fast DDS 2.9 implements it: PKI-DH
/// authentication, Access-Permissions access control, AES-GCM-GMAC crypto): the files one
/// participant needs, laid out as scripts/dds-security.sh makes them. No Fast DDS type here.
#include <string>
#include <vector>

namespace tma::dds {

/// The roles scripts/dds-security.sh makes an identity and permissions for, and who takes
/// each: service (tma-advisord), source (tma-plant, tma-replay), display (tma-display).
inline const char* const kSecurityRoles[] = {"service", "source", "display"};

/// The six files of one secured participant (absolute or relative paths, no "file:").
/// All empty: security off (the default; Fast DDS's open domain).
struct SecurityFiles {
  std::string identity_ca;     ///< CA that signed every identity (PKI-DH identity_ca)
  std::string certificate;     ///< this participant's X.509 certificate (identity_certificate)
  std::string private_key;     ///< its private key (private_key), PEM without passphrase
  std::string permissions_ca;  ///< CA that signed governance and permissions
  std::string governance;      ///< the domain's rules, S/MIME-signed (.p7s)
  std::string permissions;     ///< this participant's grants, S/MIME-signed (.p7s)

  bool enabled() const { return !certificate.empty(); }
  /// The six paths in the order above.
  std::vector<std::string> paths() const {
    return {identity_ca, certificate, private_key, permissions_ca, governance, permissions};
  }
};

/// The files of `role` in `dir` (the folder scripts/dds-security.sh made): dir/ca_cert.pem
/// (both CAs), dir/governance.p7s, dir/<role>/{cert.pem,key.pem,permissions.p7s}. Does not
/// check that they exist (the Domain does, naming the missing one). Throws
/// std::invalid_argument naming the allowed roles for another role.
SecurityFiles security_files(const std::string& dir, const std::string& role);

/// The first of `files`' paths that is not a readable regular file, or "" when all are.
std::string first_missing_security_file(const SecurityFiles& files);

} // namespace tma::dds
