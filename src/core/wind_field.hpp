#pragma once
/// @file wind_field.hpp
/// @brief Host owner of a wind model: validates the settings, builds the grid, computes the
/// Cholesky factors once (start-up), and owns every array a WindModel points to. Copies
/// are deep, and view() points into the copy it is called on, so a copied SmcProblem
/// stays valid.
#include <cstddef>
#include <vector>

#include "model_settings.hpp"
#include "wind_model.hpp"
#include "wind_settings.hpp"

namespace tma {

/// The grid of the settings: [-w, w] east and north with w = half_width_m, or the TMA
/// radius when that is 0 (SPEC defaults: the grid spans the TMA square), z_min..z_max up.
WindGrid make_wind_grid(const WindGridSettings& s, real tma_radius_m);

class WindField {
 public:
  /// Calm: no wind at all. Build one from WindSettings for the SPEC defaults.
  WindField() = default;

  /// Throws std::invalid_argument for a setting out of range (validate_wind_settings) and
  /// std::runtime_error when the covariance is not positive definite. The step dt and the
  /// TMA radius come from the prediction model. With sigma(z) = 0 at every node the model
  /// is the nominal wind alone and no Cholesky factor is computed (SPEC E9).
  WindField(const WindSettings& settings, const ModelSettings& model);

  /// The model, pointing into this object's storage (host memory).
  WindModel view() const { return view_on(storage_.data()); }

  /// The model pointing into a copy of storage() elsewhere (e.g. device memory): a GPU
  /// backend uploads storage() once per problem and passes view_on(device_pointer).
  WindModel view_on(const real* storage) const;

  /// Every array of the model, contiguous: Q-hat, Q, then the nominal tables.
  const std::vector<real>& storage() const { return storage_; }

 private:
  /// Offsets into storage_ of each array; -1 when absent.
  struct Layout {
    long q0 = -1, q = -1;
    long nominal_at = -1, nominal_u = -1, nominal_v = -1;
  };

  void build_correlated(const WindSettings& s, const ModelSettings& model);
  void build_nominal(const NominalWindSettings& n);
  long append(const std::vector<real>& values);

  WindModel model_;  ///< scalars; pointers stay null here, view_on() fills them
  Layout layout_;
  std::vector<real> storage_;
};

} // namespace tma
