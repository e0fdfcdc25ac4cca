#include "security.hpp"

#include <filesystem>
#include <fstream>
#include <stdexcept>

namespace tma::dds {

SecurityFiles security_files(const std::string& dir, const std::string& role) {
  bool known = false;
  for (const char* r : kSecurityRoles) known = known || role == r;
  if (!known) throw std::invalid_argument("dds security role '" + role + "': allowed are service, source, display");
  const std::filesystem::path d(dir);
  SecurityFiles f;
  f.identity_ca = (d / "ca_cert.pem").string();
  f.permissions_ca = f.identity_ca;
  f.governance = (d / "governance.p7s").string();
  f.certificate = (d / role / "cert.pem").string();
  f.private_key = (d / role / "key.pem").string();
  f.permissions = (d / role / "permissions.p7s").string();
  return f;
}

std::string first_missing_security_file(const SecurityFiles& files) {
  for (const std::string& p : files.paths()) {
    std::error_code ec;
    if (p.empty() || !std::filesystem::is_regular_file(p, ec) || !std::ifstream(p).good()) return p.empty() ? "(empty path)" : p;
  }
  return "";
}

} // namespace tma::dds
