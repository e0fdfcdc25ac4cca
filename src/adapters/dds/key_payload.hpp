#pragma once
/// @file key_payload.hpp
/// @brief Reads back an aircraft id from an instance handle that Fast DDS 2.9 filled with a
/// key-only payload instead of a key hash (disposals from other vendors).
///
/// Why. A writer disposes or unregisters an instance with a DATA submessage that carries the
/// serialized key (the key flag: encapsulation header, then the key in CDR) and, if it
/// sends one, the key hash in the inline QoS. Fast DDS 2.9's MessageReceiver copies a
/// key-only payload of at most 16 bytes into the instance handle as is, over the key hash
/// (later Fast DDS versions keep the key hash). Cyclone DDS sends such payloads: for the
/// id "CYC2" the handle became 00 01 00 03 | 05 00 00 00 | 'C' 'Y' 'C' '2' 00 ..., no
/// instance the reader knows, so the disposal was lost and the aircraft coasted until it
/// was dropped as stale. An id of up to 7 characters fits such a payload and is read back
/// here; with a longer one the payload exceeds 16 bytes, Fast DDS leaves the handle alone
/// and finds the instance itself (seen with Cyclone's "CYCLONE03", sent without a key hash).
#include <cstdint>
#include <string>

namespace tma::dds {

/// The string key in `handle` when it holds an encapsulated CDR key payload (CDR or XCDR2,
/// either endianness: a 4-byte header, a 4-byte length counting the NUL, the characters,
/// the NUL); empty otherwise.
std::string id_from_key_payload(const std::uint8_t (&handle)[16]);

} // namespace tma::dds
