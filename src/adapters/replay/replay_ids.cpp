#include "replay_ids.hpp"

#include <cstdint>

namespace tma::replay {
namespace {

std::uint64_t fnv1a(const std::string& s, std::uint64_t salt) {
  std::uint64_t h = 14695981039346656037ull ^ salt;
  for (const char c : s) {
    h ^= static_cast<unsigned char>(c);
    h *= 1099511628211ull;
  }
  return h;
}

std::string base36(std::uint64_t v, std::size_t digits) {
  static constexpr char kDigits[] = "0123456789abcdefghijklmnopqrstuvwxyz";
  std::string out(digits, '0');
  for (std::size_t i = digits; i-- > 0;) {
    out[i] = kDigits[v % 36];
    v /= 36;
  }
  return out;
}

} // namespace

std::string feed_id(const std::string& flight_id, std::size_t max_chars, std::set<std::string>& taken) {
  constexpr std::size_t kHashDigits = 5;
  if (flight_id.size() <= max_chars && taken.insert(flight_id).second) return flight_id;
  const std::size_t keep = max_chars > kHashDigits + 1 ? max_chars - kHashDigits - 1 : 0;
  // A second flight with the same key (a hash collision, or an id equal to another's
  // shortened key) takes the next salt.
  for (std::uint64_t salt = 0;; ++salt) {
    std::string id = flight_id.substr(0, keep) + "~" + base36(fnv1a(flight_id, salt), kHashDigits);
    if (taken.insert(id).second) return id;
  }
}

} // namespace tma::replay
