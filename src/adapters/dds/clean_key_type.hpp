#pragma once
/// @file clean_key_type.hpp
/// @brief The generated type support of a keyed topic, with the key buffer cleared before
/// every key hash.
///
/// Why. fastddsgen 2.3's getKey serializes the key into a 16-byte buffer that it never
/// clears, and for a key of at most 16 bytes (our `string<11>` id) the buffer is the key
/// hash. After a longer id, a shorter one kept the longer one's tail past its NUL: "ARR1"
/// hashed as 00000005 41525231 00 4e453033 000000 after "CYCLONE03" (seen in tma-advisord,
/// for samples that came without a key hash). Its samples then belonged to another
/// instance than its disposal (the writer's key hash, clean), so the disposal was lost and
/// the aircraft coasted until dropped as stale. With an MD5 hash (the old `string<16>`) only
/// the serialized bytes were hashed and the tail did not matter.
#include <cstddef>
#include <cstring>

#include <fastdds/rtps/common/InstanceHandle.h>

namespace tma::dds {

template <class Generated>
class CleanKeyType : public Generated {
 public:
  bool getKey(void* data, eprosima::fastrtps::rtps::InstanceHandle_t* handle, bool force_md5 = false) override {
    // The buffer holds at least the 16 bytes of a key hash (the generated constructor
    // allocates max(key size, 16)); an MD5 hash covers only the serialized bytes.
    std::memset(this->m_keyBuffer, 0, kKeyHashBytes);
    return Generated::getKey(data, handle, force_md5);
  }

 private:
  static constexpr std::size_t kKeyHashBytes = 16;
};

} // namespace tma::dds
