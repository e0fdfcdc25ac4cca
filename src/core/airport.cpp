#include "airport.hpp"

#include <stdexcept>

namespace tma {

const Runway& Airport::runway(const std::string& runway_name) const {
  for (const Runway& r : runways) {
    if (r.name == runway_name) return r;
  }
  throw std::out_of_range("airport '" + name + "' has no runway '" + runway_name + "'");
}

} // namespace tma
