#pragma once
/// @file raw_http.hpp
/// @brief Sends bytes to a loopback port as they are (no client library to tidy a hostile
/// request up first) and returns the status code of the answer's first line (0: none).
#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <sys/time.h>
#include <unistd.h>

#include <string>

namespace tma::display::test {

inline int raw_status(int port, const std::string& request) {
  const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
  if (fd < 0) return 0;
  timeval tv{5, 0};
  ::setsockopt(fd, SOL_SOCKET, SO_RCVTIMEO, &tv, sizeof tv);
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  addr.sin_port = htons(static_cast<std::uint16_t>(port));
  addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  int status = 0;
  if (::connect(fd, reinterpret_cast<sockaddr*>(&addr), sizeof addr) == 0) {
    std::size_t sent = 0;
    while (sent < request.size()) {
      const ssize_t n = ::send(fd, request.data() + sent, request.size() - sent, MSG_NOSIGNAL);
      if (n <= 0) break;  // the server may close early on a request it refuses
      sent += static_cast<std::size_t>(n);
    }
    char buf[64] = {};
    const ssize_t got = ::recv(fd, buf, sizeof buf - 1, 0);
    const std::string line(buf, got > 0 ? static_cast<std::size_t>(got) : 0);
    if (line.rfind("HTTP/1.", 0) == 0 && line.size() >= 12) status = std::stoi(line.substr(9, 3));
  }
  ::close(fd);
  return status;
}

inline std::string get_request(const std::string& target, const std::string& extra_headers = "") {
  return "GET " + target + " HTTP/1.1\r\nHost: 127.0.0.1\r\n" + extra_headers + "Connection: close\r\n\r\n";
}

} // namespace tma::display::test
