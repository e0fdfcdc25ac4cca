#pragma once
/// @file openap_loader.hpp
/// @brief Reads an OpenAP data folder (laid out like `../shared/data/openap`) into
/// `tma::PerformanceParams`: `aircraft/<type>.yml`, `dragpolar/<type>.yml` (or the aircraft
/// file's `drag` block), `engine/engines.csv`, `fuel/fuel_models.csv` and
/// `aircraft/_synonym.csv` (and `dragpolar/_synonym.csv`). The formulas are the data
/// README's "OpenAP model, as formulas".
///
/// A type with an aircraft file gets real performance wherever the data allow (issue 16):
/// - no row in `fuel_models.csv`: OpenAP's `default` row, scaled by the take-off fuel flow of
///   the type's own default engine, as OpenAP's `fuel.py` does (`FuelModelSource::DefaultRow`);
/// - no drag polar (no `dragpolar/<type>.yml`, no drag block in its aircraft file): the polar
///   of its synonym (`dragpolar/_synonym.csv`, then `aircraft/_synonym.csv`), else of the
///   type with a polar nearest by MTOW (`DragPolarSource::Borrowed`, naming the donor);
/// - an engine name with no exact row in `engines.csv`: the first row whose name starts with
///   it, as OpenAP's `prop.engine` does ("LEAP-1B" -> "LEAP-1B21").
/// Only a type whose engine is nowhere, or a folder with no `default` fuel row, stays
/// incomplete (the catalogue then gives it a flagged surrogate).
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
  /// `dragpolar/_synonym.csv`, upper case (orig -> new); empty when the file is absent.
  const std::map<std::string, std::string>& drag_synonyms() const { return drag_synonyms_; }
  /// The fuel model of a type (by `typecode`, case-insensitive), if listed. The `default`
  /// row is `fuel_model("default")`.
  std::optional<FuelModel> fuel_model(const std::string& type) const;
  /// An engine by name, case-insensitive: the row of that name, else (as OpenAP's
  /// prop.engine) the first row in file order whose name starts with it; `name` of the
  /// result is the row's own. Nothing when no row matches.
  std::optional<EngineRecord> engine(const std::string& name) const;

 private:
  std::string dir_;
  std::map<std::string, std::string> aircraft_files_;    // upper type -> path
  std::map<std::string, std::string> dragpolar_files_;   // upper type -> path
  std::map<std::string, std::string> synonyms_;          // upper orig -> upper new
  std::map<std::string, std::string> drag_synonyms_;     // dragpolar/_synonym.csv
  CsvTable fuel_;
  CsvTable engines_;
  std::map<std::string, std::size_t> fuel_rows_;    // upper typecode -> row
  std::map<std::string, std::size_t> engine_rows_;  // upper name -> row
};

/// Where a type's fuel-flow fit came from.
enum class FuelModelSource {
  Own,         ///< its own row of `fuel/fuel_models.csv`
  DefaultRow,  ///< OpenAP's `default` row, scaled by its default engine's take-off fuel flow
};

/// Where a type's drag polar came from.
enum class DragPolarSource {
  DragpolarFile,  ///< `dragpolar/<type>.yml`
  AircraftFile,   ///< the `drag` block of `aircraft/<type>.yml`
  Borrowed,       ///< another type's polar (`OpenapType::drag_from`)
};

/// What one type of a folder gave.
struct OpenapType {
  std::string type;          ///< upper-case ICAO type
  double mtow_kg = 0;        ///< from the aircraft file; known even when the type is incomplete
  bool complete = false;     ///< fuel model and engines found; `params` finalised and validated
  std::string missing;       ///< why the type is not complete (an engine or the default fuel row absent)
  PerformanceParams params;  ///< valid only when complete
  // Provenance (meaningful when complete).
  FuelModelSource fuel_source = FuelModelSource::Own;
  std::string fuel_engine;   ///< engine the fit was made for (the `default` row's `engine_type`)
  std::string engine;        ///< engines.csv row used for the default engine
  std::string engine_asked;  ///< the aircraft file's `engine.default` (differs: a prefix match)
  DragPolarSource drag_source = DragPolarSource::DragpolarFile;
  std::string drag_file;     ///< file the polar's coefficients were read from (the donor's when borrowed)
  std::string drag_from;     ///< Borrowed: the upper-case type whose polar is used
  std::string drag_rule;     ///< Borrowed: which rule chose it ("synonym in ...", "nearest MTOW ...")
};

/// Loads one type that has an aircraft file. A missing engine row, or a missing fuel model
/// when the folder has no `default` row either, is not an error: the result is incomplete
/// and says why. A file that cannot be read or parsed, or a required field that is missing
/// or out of range, throws PerformanceDataError naming the file and the field.
OpenapType load_openap_type(const OpenapFolder& folder, const std::string& type);

/// One phrase each for where a complete type's fuel model and drag polar came from, e.g.
/// "own (CFM56-5B4/P x 1.030 for CFM56-5B4)", "default row x 0.800 (ff_to of PW1127G-JM)",
/// "own (dragpolar/a320.yml)", "own (aircraft/a19n.yml)",
/// "borrowed from A20N (synonym in dragpolar/_synonym.csv)".
std::string describe_fuel_model(const OpenapType& t);
std::string describe_drag_polar(const OpenapType& t);

/// Upper-cases and trims a type designator ("b738 " -> "B738").
std::string normalise_type(const std::string& type);

} // namespace tma::performance

#include "adapters/performance/performance_catalog.hpp"
