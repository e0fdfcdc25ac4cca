#pragma once
/// @file performance_catalog.hpp
/// @brief Resolves any ICAO aircraft type to a row of a performance table (SPEC "Unknown
/// aircraft types"): the type's own OpenAP data, else a flagged surrogate from OpenAP's
/// synonym table, else the nearest type with data by MTOW (when the MTOW is known), else the
/// A320. An aircraft is never dropped because its type is unknown. A type with an aircraft
/// file is complete wherever the data allow (the `default` fuel row, a borrowed drag polar:
/// see openap_loader.hpp), and `type_models()` says which model each type got.
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "core/performance_params.hpp"

namespace tma::performance {

/// How one requested type was resolved.
struct TypeResolution {
  int index = 0;               ///< into PerformanceCatalog::table()
  std::string requested_type;  ///< as given
  std::string model_type;      ///< upper-case type whose data is used
  bool surrogate = false;      ///< data borrowed from another type
  std::string reason;          ///< why a surrogate, and which rule chose it; empty otherwise
  std::string model;           ///< the model type's TypeModel::summary()
  /// Complete, but with OpenAP's default fuel row or another type's drag polar.
  bool partial_data = false;
  /// What a tool says of the type when it loads a scenario (empty: nothing to say): for a
  /// surrogate, a warning; for partial data, which model it got.
  std::string note() const;
};

/// Which model one type got (issue 16), for listings and logs.
struct TypeModel {
  std::string type;          ///< upper case
  double mtow_kg = 0;        ///< from its aircraft file (the record's for the built-in)
  bool surrogate = false;    ///< no complete data of its own: flown on `surrogate_of`'s
  std::string surrogate_of;  ///< the model type of a surrogate
  std::string fuel_model;    ///< "own (engine)", "default row x s (ff_to of engine)", "surrogate of Y"
  std::string drag_polar;    ///< "own (dragpolar/)", "own (aircraft file)", "borrowed from X (rule)", "surrogate of Y"
  std::string reason;        ///< a surrogate's: why, and which rule chose it
  bool default_fuel_row = false;  ///< complete with OpenAP's `default` fuel row
  bool borrowed_drag = false;     ///< complete with another type's drag polar
  /// One phrase: "fuel model own (...); drag polar own (...)", "fuel model default row x
  /// 0.800 (...); drag polar borrowed from X (...)", "full surrogate of Y: reason".
  std::string summary() const;
};

class PerformanceCatalog {
 public:
  /// With an empty path only the built-in A320 (`tma::a320_performance()`) is known. With an
  /// OpenAP folder every type there is loaded once, here (with the default fuel row or a
  /// borrowed drag polar where it lacks its own); a type with an aircraft file that still
  /// cannot be completed (its engine in no engines.csv row) is remembered (with its MTOW) as
  /// needing a surrogate. The A320 fallback is the folder's A320 when complete, else the built-in.
  /// Throws PerformanceDataError (a std::runtime_error) naming the file and field when the
  /// folder or a file in it is missing, unreadable or holds bad values.
  explicit PerformanceCatalog(const std::string& openap_dir = {});

  /// Case-insensitive. `mtow_hint_kg` (e.g. from a flight plan's weight class) is used for
  /// the nearest-MTOW rule only when the type has no aircraft file giving its MTOW. Never
  /// throws for an unknown or malformed type. Appends a table row the first time a
  /// (model type, surrogate) pair is used; earlier indices stay valid.
  TypeResolution resolve(const std::string& icao_type, std::optional<double> mtow_hint_kg = std::nullopt);

  /// Rows handed out by resolve(); a model type appears once as itself and at most once as
  /// a surrogate (whose row has `surrogate` set).
  const std::vector<PerformanceParams>& table() const { return table_; }
  /// Model type of each table row.
  const std::vector<std::string>& table_types() const { return table_types_; }
  /// Upper-case types with full data, sorted (always includes A320).
  std::vector<std::string> types_with_data() const;
  /// Parameters of a type with full data (nullptr when it has none); case-insensitive.
  const PerformanceParams* find(const std::string& icao_type) const;
  /// Which model each type got: every type with an aircraft file, sorted, and the built-in
  /// A320 when it stands in for the folder's (or there is no folder).
  std::vector<TypeModel> type_models() const;
  /// The model any type string would get (as resolve() would, without adding a row).
  TypeModel model_of(const std::string& icao_type, std::optional<double> mtow_hint_kg = std::nullopt) const;

 private:
  int row(const std::string& model_type, bool surrogate);
  TypeResolution surrogate_for(const std::string& type, std::optional<double> mtow_hint_kg) const;

  std::map<std::string, PerformanceParams> complete_;  // upper type -> finalised params
  std::map<std::string, TypeModel> models_;            // complete types -> their model
  std::map<std::string, double> incomplete_mtow_;      // types with an aircraft file only
  std::map<std::string, std::string> incomplete_why_;
  std::map<std::string, std::string> synonyms_;        // upper orig -> upper new
  std::vector<PerformanceParams> table_;
  std::vector<std::string> table_types_;
  std::map<std::pair<std::string, bool>, int> rows_;
};

/// The catalogue's type_models() as a Markdown table (type, MTOW, fuel model, drag polar),
/// for `tma-sim --list-types` and the README.
std::string type_models_markdown(const PerformanceCatalog& catalog);

} // namespace tma::performance
