#include "key_payload.hpp"

namespace tma::dds {

std::string id_from_key_payload(const std::uint8_t (&handle)[16]) {
  // Encapsulation identifiers (DDS-XTypes 7.6.3.1.2): CDR_BE 0, CDR_LE 1, CDR2_BE 6,
  // CDR2_LE 7; a key-only payload of a final type uses one of these.
  const unsigned encapsulation = (static_cast<unsigned>(handle[0]) << 8) | handle[1];
  if (encapsulation != 0 && encapsulation != 1 && encapsulation != 6 && encapsulation != 7) return {};
  const bool little_endian = (encapsulation & 1u) != 0;
  std::uint32_t length = 0;  // characters + NUL
  for (int i = 0; i < 4; ++i) {
    const std::uint32_t byte = handle[little_endian ? 7 - i : 4 + i];
    length = (length << 8) | byte;
  }
  constexpr std::uint32_t kRoom = 16 - 8;  // what is left after the header and the length
  if (length < 2 || length > kRoom || handle[8 + length - 1] != 0) return {};
  std::string id;
  for (std::uint32_t i = 0; i + 1 < length; ++i) {
    const char c = static_cast<char>(handle[8 + i]);
    if (c < 0x21 || c > 0x7e) return {};  // not a printable id: not such a payload
    id += c;
  }
  return id;
}

} // namespace tma::dds
