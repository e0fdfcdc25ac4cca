#pragma once
/// @file openap_loader.hpp
/// @brief Reads an OpenAP data folder (laid out like `../shared/data/openap`) into
/// `tma::PerformanceParams`: `aircraft/<type>.yml`, `dragpolar/<type>.yml` (or the aircraft
/// file's `drag` block), `engine/engines.csv`, `fuel/fuel_models.csv` and
/// `aircraft/_synonym.csv`. The formulas are the data README's "OpenAP model, as formulas".
///
/// The catalogue that resolves any ICAO type (with surrogates, SPEC "Unknown aircraft
/// types") is `PerformanceCatalog`, included below; most callers need only that.
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "adapters/performance/csv_table.hpp"
#include "adapters/performance/performance_data_error.hpp"
#include "core/performance_params.hpp"

namespace tma::performance {

/// One row of `fuel/fuel_models.csv`: the acropole-derived fit and the engine it was fitted to.
struct FuelModel {
  std::string engine_type;
  double c1 = 0, c2 = 0, c3 = 0;
};

/// The columns of one `engine/engines.csv` row that the model uses.
struct EngineRecord {
  std::string name;
  double bpr = 0;
  double max_thrust_n = 0;     ///< static take-off thrust, one engine
  double ff_to_kgps = 0;       ///< ICAO take-off fuel flow, one engine
  double cruise_thrust_n = 0;  ///< 0 when the cell is blank
  double cruise_mach = 0;      ///< 0 when the cell is blank
};

/// The tables of one OpenAP folder that are shared by every type, and the list of its
/// aircraft files. Rows are parsed when asked for, so a blank cell in a row no type uses is
/// no error; a bad cell in a row that is used throws, naming file, line and column.
class OpenapFolder {
 public:
  /// Throws PerformanceDataError when the folder, `aircraft/`, `fuel/fuel_models.csv` or
  /// `engine/engines.csv` is missing or a required column is absent. `aircraft/_synonym.csv`
  /// is optional (no synonyms without it).
  explicit OpenapFolder(std::string dir);

  const std::string& dir() const { return dir_; }
  /// Upper-case types that have an `aircraft/<type>.yml`, sorted.
  std::vector<std::string> aircraft_types() const;
  /// Path of a type's aircraft file (empty when there is none); type is case-insensitive.
  std::string aircraft_file(const std::string& type) const;
  /// Path of a type's drag-polar file (empty when there is none).
  std::string dragpolar_file(const std::string& type) const;
  /// OpenAP's synonym (upper case) of a type, if listed.
  std::optional<std::string> synonym(const std::string& type) const;
  /// The whole synonym table, upper case (orig -> new).
  const std::map<std::string, std::string>& synonyms() const { return synonyms_; }
  /// The fuel model of a type (by `typecode`, case-insensitive), if listed.
  std::optional<FuelModel> fuel_model(const std::string& type) const;
  /// An engine by name (case-insensitive, as OpenAP's prop.engine), if listed.
  std::optional<EngineRecord> engine(const std::string& name) const;

 private:
  std::string dir_;
  std::map<std::string, std::string> aircraft_files_;    // upper type -> path
  std::map<std::string, std::string> dragpolar_files_;   // upper type -> path
  std::map<std::string, std::string> synonyms_;          // upper orig -> upper new
  CsvTable fuel_;
  CsvTable engines_;
  std::map<std::string, std::size_t> fuel_rows_;    // upper typecode -> row
  std::map<std::string, std::size_t> engine_rows_;  // upper name -> row
};

/// What one type of a folder gave.
struct OpenapType {
  std::string type;          ///< upper-case ICAO type
  double mtow_kg = 0;        ///< from the aircraft file; known even when the type is incomplete
  bool complete = false;     ///< fuel model and engines found; `params` finalised and validated
  std::string missing;       ///< why the type is not complete (a fuel model or engine row absent)
  PerformanceParams params;  ///< valid only when complete
};

/// Loads one type that has an aircraft file. A missing fuel model or engine row is not an
/// error: the result is incomplete and says why. A file that cannot be read or parsed, or a
/// required field that is missing or out of range, throws PerformanceDataError naming the
/// file and the field.
OpenapType load_openap_type(const OpenapFolder& folder, const std::string& type);

/// Upper-cases and trims a type designator ("b738 " -> "B738").
std::string normalise_type(const std::string& type);

} // namespace tma::performance

#include "adapters/performance/performance_catalog.hpp"
