#include "wind_truth.hpp"

#include <stdexcept>
#include <string>

#include "philox.hpp"
#include "wind_disturbance.hpp"

namespace tma {

WindTruth::WindTruth(const WindSettings& settings, const ModelSettings& model, std::uint64_t seed)
    : field_(settings, model), model_(field_.view()), dt_s_(model.dt_s), seed_(seed) {}

void WindTruth::advance_to(int step) {
  if (step < step_) {
    throw std::logic_error("WindTruth: step " + std::to_string(step) + " is before the current step " +
                           std::to_string(step_));
  }
  while (step_ < step) {
    ++step_;
    RngStream rng(seed_, RngPurpose::PlantDisturbance, static_cast<std::uint32_t>(step_), 0, 0, 0);
    if (step_ == 0) wind_begin(model_, rng, state_);
    else wind_advance(model_, rng, state_);
  }
}

Wind WindTruth::at(real x_m, real y_m, real z_m) const {
  return wind_at(model_, state_, x_m, y_m, z_m, static_cast<real>(step_) * dt_s_);
}

} // namespace tma
