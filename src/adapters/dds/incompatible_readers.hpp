#pragma once
/// @file incompatible_readers.hpp
/// @brief What a source says when a reader asks for QoS its writer cannot offer (issue 17:
/// a mismatch is never silent): such a reader never matches and hears none of its samples.
#include <cstdint>
#include <string>

#include "endpoints.hpp"

namespace tma::dds {

/// The warning for `q` when its count grew past `seen` (then updated), naming the writer as
/// `writer_what`; empty when nothing is new.
inline std::string incompatible_readers_news(const IncompatibleQos& q, std::uint32_t& seen,
                                             const std::string& writer_what) {
  if (q.total <= seen) return {};
  seen = q.total;
  return writer_what + ": a reader requests QoS this writer cannot offer (" + q.last_policy + "; " +
         std::to_string(q.total) + " such reader" + (q.total == 1 ? "" : "s") +
         " so far): it hears none of these samples. See docs/dds-interface.md for what each topic offers.";
}

}  // namespace tma::dds
