#pragma once
/// @file wind_truth.hpp
/// @brief The plant's truth wind (tma-sim): ONE realisation of the field that evolves across
/// plant steps, W(k+1) = a W(k) + Q v(k+1), rather than a fresh draw each step, so the
/// plant's wind has the time correlation the model claims. Its normals come from
/// RngPurpose::PlantDisturbance keyed by the step, so a run replays exactly and the
/// optimiser's own streams never see them.
#include <cstdint>

#include "aircraft_state.hpp"
#include "wind_field.hpp"
#include "wind_model.hpp"

namespace tma {

class WindTruth {
 public:
  WindTruth(const WindSettings& settings, const ModelSettings& model, std::uint64_t seed);
  // The model points into field_: a copy would point into the original.
  WindTruth(const WindTruth&) = delete;
  WindTruth& operator=(const WindTruth&) = delete;

  /// Moves the realisation to plant step `step` (>= the current one): step 0 draws W(0),
  /// each later step one AR(1) update. Throws std::logic_error when going backwards.
  void advance_to(int step);

  /// Wind at a position during the current step (time step * dt).
  Wind at(real x_m, real y_m, real z_m) const;

  int step() const { return step_; }

 private:
  WindField field_;
  WindModel model_;
  WindState state_;
  real dt_s_;
  std::uint64_t seed_;
  int step_ = -1;  ///< none drawn yet
};

} // namespace tma
