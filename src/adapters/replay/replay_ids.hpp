#pragma once
/// @file replay_ids.hpp
/// @brief Keys for the live feed from data set flight ids, which may be longer than the feed
/// allows (a bounded IDL string would cut them silently and could merge two flights).
#include <cstddef>
#include <set>
#include <string>

namespace tma::replay {

/// `flight_id` itself when it fits in `max_chars`, else its first characters, '~' and five
/// base-36 digits of a hash of the whole id, unique among `taken` (which it joins). Stable:
/// the same id always gives the same key unless the key is taken.
std::string feed_id(const std::string& flight_id, std::size_t max_chars, std::set<std::string>& taken);

} // namespace tma::replay
