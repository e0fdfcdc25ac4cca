// Issue 16 part 1, "Real types": every type of the shared OpenAP folder loads complete; a
// type with no row in fuel_models.csv takes the `default` row scaled by its own default
// engine's take-off fuel flow (OpenAP fuel.py); a type with no drag polar borrows its
// synonym's or the nearest type's by MTOW, flagged. Expected values are worked out here from
// the CSV and YAML files themselves, not by the loader.
#include <gtest/gtest.h>

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "adapters/performance/openap_loader.hpp"
#include "core/fuel_flow.hpp"
#include "core/performance.hpp"
#include "openap_test_data.hpp"

namespace tma::performance {
namespace {

using testing::openap_dir;
using testing::ScratchOpenap;

// The 37 aircraft files of ../shared/data/openap (junzis/openap d9eb824).
const std::vector<std::string> kSharedTypes = {
    "A19N", "A20N", "A21N", "A318", "A319", "A320", "A321", "A332", "A333", "A343", "A359", "A388", "B37M",
    "B38M", "B39M", "B3XM", "B734", "B737", "B738", "B739", "B744", "B748", "B752", "B763", "B772", "B773",
    "B77W", "B788", "B789", "C550", "CRJ9", "E145", "E170", "E190", "E195", "E75L", "GLF6"};

std::string upper(std::string s) {
  for (char& c : s) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return s;
}

// A minimal CSV reader for the test's own look-ups (quoted cells may hold commas).
std::vector<std::vector<std::string>> read_csv(const std::string& path) {
  std::ifstream in(path);
  std::vector<std::vector<std::string>> rows;
  std::string line;
  while (std::getline(in, line)) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    std::vector<std::string> cells(1);
    bool quoted = false;
    for (const char c : line) {
      if (c == '"') {
        quoted = !quoted;
      } else if (c == ',' && !quoted) {
        cells.emplace_back();
      } else {
        cells.back() += c;
      }
    }
    rows.push_back(cells);
  }
  return rows;
}

std::size_t col(const std::vector<std::string>& header, const std::string& name) {
  for (std::size_t i = 0; i < header.size(); ++i) {
    if (header[i] == name) return i;
  }
  ADD_FAILURE() << "no column " << name;
  return 0;
}

struct CsvFuelRow {
  std::string engine;
  double c1 = 0, c2 = 0, c3 = 0;
};

std::optional<CsvFuelRow> csv_fuel_row(const std::string& dir, const std::string& typecode) {
  const auto rows = read_csv(dir + "/fuel/fuel_models.csv");
  const auto& h = rows.at(0);
  for (std::size_t r = 1; r < rows.size(); ++r) {
    if (upper(rows[r][col(h, "typecode")]) != upper(typecode)) continue;
    return CsvFuelRow{rows[r][col(h, "engine_type")], std::stod(rows[r][col(h, "c1")]),
                      std::stod(rows[r][col(h, "c2")]), std::stod(rows[r][col(h, "c3")])};
  }
  return std::nullopt;
}

struct CsvEngine {
  std::string name;
  double ff_to = 0, max_thrust = 0;
};

// OpenAP prop.engine: the first row, in file order, whose upper-case name starts with the name.
std::optional<CsvEngine> csv_engine_prefix(const std::string& dir, const std::string& name) {
  const auto rows = read_csv(dir + "/engine/engines.csv");
  const auto& h = rows.at(0);
  for (std::size_t r = 1; r < rows.size(); ++r) {
    if (upper(rows[r][col(h, "name")]).rfind(upper(name), 0) != 0) continue;
    return CsvEngine{rows[r][col(h, "name")], std::stod(rows[r][col(h, "ff_to")]),
                     std::stod(rows[r][col(h, "max_thrust")])};
  }
  return std::nullopt;
}

YAML::Node aircraft_yaml(const std::string& dir, const std::string& type) {
  std::string lower = type;
  for (char& c : lower) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return YAML::LoadFile(dir + "/aircraft/" + lower + ".yml");
}

TEST(PerformanceRealTypes, EverySharedTypeIsCompleteAndValid) {
  const OpenapFolder folder(openap_dir());
  const std::vector<std::string> types = folder.aircraft_types();
  for (const std::string& t : kSharedTypes) {
    EXPECT_NE(std::find(types.begin(), types.end(), t), types.end()) << t << " has no aircraft file";
  }
  PerformanceCatalog catalog(openap_dir());
  for (const std::string& t : types) {
    const OpenapType o = load_openap_type(folder, t);
    ASSERT_TRUE(o.complete) << t << ": " << o.missing;
    EXPECT_TRUE(validate_performance(o.params).empty()) << t << ": " << validate_performance(o.params);
    EXPECT_FALSE(o.params.surrogate) << t;
    const TypeResolution r = catalog.resolve(t);
    EXPECT_FALSE(r.surrogate) << t << ": " << r.reason;
    EXPECT_EQ(r.model_type, t);
    EXPECT_FALSE(r.model.empty()) << t;
  }
  const std::vector<TypeModel> models = catalog.type_models();
  EXPECT_EQ(models.size(), types.size());
  for (const TypeModel& m : models) EXPECT_FALSE(m.surrogate) << m.type << ": " << m.summary();
}

// B752 (51 flights on the SFO day) has no fuel_models.csv row: the default row, with
// s = ff_to of RB211-535E4 in kg/s, as OpenAP's fuel.py (`scale = self.engine["ff_to"]`).
TEST(PerformanceRealTypes, TypeWithoutFuelRowTakesScaledDefaultRow) {
  const std::string dir = openap_dir();
  ASSERT_FALSE(csv_fuel_row(dir, "B752").has_value()) << "the data now has a B752 row; pick another type";
  const std::optional<CsvFuelRow> def = csv_fuel_row(dir, "default");
  ASSERT_TRUE(def.has_value());
  const std::string engine_name = aircraft_yaml(dir, "B752")["engine"]["default"].as<std::string>();
  EXPECT_EQ(engine_name, "RB211-535E4");
  const std::optional<CsvEngine> eng = csv_engine_prefix(dir, engine_name);
  ASSERT_TRUE(eng.has_value());
  const double expected_scale = eng->ff_to;  // 1.85 kg/s in the shared data
  EXPECT_NEAR(expected_scale, 1.85, 1e-9);

  const OpenapFolder folder(dir);
  const OpenapType t = load_openap_type(folder, "b752");
  ASSERT_TRUE(t.complete) << t.missing;
  EXPECT_EQ(t.fuel_source, FuelModelSource::DefaultRow);
  EXPECT_EQ(t.engine, "RB211-535E4");
  EXPECT_FLOAT_EQ(t.params.fuel_scale, static_cast<float>(expected_scale));
  EXPECT_FLOAT_EQ(t.params.fuel_c1, static_cast<float>(def->c1));
  EXPECT_FLOAT_EQ(t.params.fuel_c2, static_cast<float>(def->c2));
  EXPECT_FLOAT_EQ(t.params.fuel_c3, static_cast<float>(def->c3));
  EXPECT_FLOAT_EQ(t.params.engine_max_thrust_n, static_cast<float>(eng->max_thrust));

  // The flow at half thrust (inside the soft clamp), from the formula of the data README.
  const double n = 2, x = 0.5;
  const double per_engine = def->c1 - std::exp(-def->c2 * (x * std::exp(def->c3 * x) - std::log(def->c1) / def->c2));
  const double expected_ff = n * expected_scale * per_engine;
  const real thrust = static_cast<real>(n * x * eng->max_thrust);
  EXPECT_NEAR(fuel_flow_kgps(t.params, thrust), expected_ff, 1e-4 * expected_ff);

  PerformanceCatalog c(dir);
  const TypeResolution r = c.resolve("B752");
  EXPECT_FALSE(r.surrogate);
  EXPECT_NE(r.model.find("fuel model default row"), std::string::npos) << r.model;
  EXPECT_NE(r.model.find("RB211-535E4"), std::string::npos) << r.model;
  const TypeModel m = c.model_of("b752");
  EXPECT_TRUE(m.default_fuel_row);
  EXPECT_FALSE(m.borrowed_drag);
}

// Every shared type without a row gets the default row with its own engine's ff_to.
// What the tools log of a type (TypeResolution::note): a surrogate names its model type;
// a type on the default fuel row says so; a type with all its own data says nothing.
TEST(PerformanceRealTypes, TheNoteSaysHowATypeIsFlown) {
  PerformanceCatalog catalog(openap_dir());
  const TypeResolution default_row = catalog.resolve("b752");
  EXPECT_TRUE(default_row.partial_data);
  EXPECT_NE(default_row.note().find("default row"), std::string::npos) << default_row.note();
  EXPECT_NE(default_row.note().find("b752"), std::string::npos) << default_row.note();  // as requested
  const TypeResolution own = catalog.resolve("A320");
  EXPECT_FALSE(own.partial_data);
  EXPECT_TRUE(own.note().empty()) << own.note();
  const TypeResolution unknown = catalog.resolve("ZZZ9");
  ASSERT_TRUE(unknown.surrogate);
  EXPECT_NE(unknown.note().find("surrogate (" + unknown.model_type + ")"), std::string::npos) << unknown.note();
}

TEST(PerformanceRealTypes, DefaultRowScaleIsOwnEngineTakeOffFlow) {
  const std::string dir = openap_dir();
  const OpenapFolder folder(dir);
  const std::optional<CsvFuelRow> def = csv_fuel_row(dir, "default");
  ASSERT_TRUE(def.has_value());
  int defaults = 0;
  for (const std::string& type : folder.aircraft_types()) {
    const OpenapType t = load_openap_type(folder, type);
    ASSERT_TRUE(t.complete) << type << ": " << t.missing;
    const std::optional<CsvEngine> eng =
        csv_engine_prefix(dir, aircraft_yaml(dir, type)["engine"]["default"].as<std::string>());
    ASSERT_TRUE(eng.has_value()) << type;
    EXPECT_EQ(t.engine, eng->name) << type;
    const std::optional<CsvFuelRow> own = csv_fuel_row(dir, type);
    if (own) {
      EXPECT_EQ(t.fuel_source, FuelModelSource::Own) << type;
      const std::optional<CsvEngine> fit = csv_engine_prefix(dir, own->engine);
      ASSERT_TRUE(fit.has_value()) << type;
      EXPECT_FLOAT_EQ(t.params.fuel_scale, static_cast<float>(eng->ff_to / fit->ff_to)) << type;
      EXPECT_FLOAT_EQ(t.params.fuel_c1, static_cast<float>(own->c1)) << type;
    } else {
      ++defaults;
      EXPECT_EQ(t.fuel_source, FuelModelSource::DefaultRow) << type;
      EXPECT_FLOAT_EQ(t.params.fuel_scale, static_cast<float>(eng->ff_to)) << type;
      EXPECT_FLOAT_EQ(t.params.fuel_c1, static_cast<float>(def->c1)) << type;
    }
  }
  EXPECT_GT(defaults, 0);
}

// B38M's default engine "LEAP-1B" has no row of that name: as OpenAP's prop.engine, the
// first row whose name starts with it.
TEST(PerformanceRealTypes, EngineByPrefixAsOpenap) {
  const std::string dir = openap_dir();
  const std::optional<CsvEngine> eng = csv_engine_prefix(dir, "LEAP-1B");
  ASSERT_TRUE(eng.has_value());
  const OpenapFolder folder(dir);
  const OpenapType t = load_openap_type(folder, "B38M");
  ASSERT_TRUE(t.complete) << t.missing;
  EXPECT_EQ(t.engine_asked, "LEAP-1B");
  EXPECT_EQ(t.engine, eng->name);
  EXPECT_FLOAT_EQ(t.params.engine_max_thrust_n, static_cast<float>(eng->max_thrust));
  EXPECT_NE(describe_fuel_model(t).find("LEAP-1B"), std::string::npos) << describe_fuel_model(t);
  // An exact name still wins over a longer one that starts with it (CFM56-5B4 vs /2, /P...).
  const std::optional<EngineRecord> exact = folder.engine("cfm56-5b4");
  ASSERT_TRUE(exact.has_value());
  EXPECT_EQ(exact->name, "CFM56-5B4");
  EXPECT_FALSE(folder.engine("NOPE-").has_value());
}

// Drops the drag block of an aircraft file (the key is renamed, so the file stays valid).
void drop_drag_block(const ScratchOpenap& s, const std::string& file) {
  ASSERT_TRUE(s.replace(file, "\ndrag:", "\nunused_drag:")) << file;
}

// A19N: no dragpolar file; without its drag block it takes its synonym's polar
// (dragpolar/_synonym.csv: a19n -> a20n).
TEST(PerformanceRealTypes, TypeWithoutDragPolarBorrowsSynonyms) {
  ScratchOpenap s;
  ASSERT_FALSE(std::filesystem::exists(s.path("dragpolar/a19n.yml")));
  drop_drag_block(s, "aircraft/a19n.yml");
  const YAML::Node a20n = YAML::LoadFile(s.path("dragpolar/a20n.yml").string());
  const OpenapFolder folder(s.dir());
  const OpenapType t = load_openap_type(folder, "A19N");
  ASSERT_TRUE(t.complete) << t.missing;
  EXPECT_EQ(t.drag_source, DragPolarSource::Borrowed);
  EXPECT_EQ(t.drag_from, "A20N");
  EXPECT_NE(t.drag_rule.find("synonym"), std::string::npos) << t.drag_rule;
  EXPECT_FLOAT_EQ(t.params.cd0, a20n["clean"]["cd0"].as<float>());
  EXPECT_FLOAT_EQ(t.params.k, a20n["clean"]["k"].as<float>());
  EXPECT_FLOAT_EQ(t.params.cd0_gear, a20n["gears"].as<float>());
  EXPECT_FLOAT_EQ(t.params.wing_area_m2, 124.0f);  // its own wing
  EXPECT_TRUE(validate_performance(t.params).empty());

  PerformanceCatalog c(s.dir());
  const TypeResolution r = c.resolve("a19n");
  EXPECT_FALSE(r.surrogate);
  EXPECT_NE(r.model.find("borrowed from A20N"), std::string::npos) << r.model;
  EXPECT_TRUE(c.model_of("A19N").borrowed_drag);
}

// B752: no synonym entry; without its dragpolar file and drag block it takes the polar of
// the type with an own polar nearest by MTOW, worked out here from the scratch files.
TEST(PerformanceRealTypes, TypeWithoutDragPolarOrSynonymBorrowsNearestByMtow) {
  ScratchOpenap s;
  std::filesystem::remove(s.path("dragpolar/b752.yml"));
  drop_drag_block(s, "aircraft/b752.yml");
  const double mtow = aircraft_yaml(s.dir(), "B752")["mtow"].as<double>();
  std::string expected;
  double best = 0;
  for (const std::string& t : kSharedTypes) {
    if (t == "B752") continue;
    std::string lower = t;
    for (char& ch : lower) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
    const YAML::Node ac = aircraft_yaml(s.dir(), t);
    const bool has_polar = std::filesystem::exists(s.path("dragpolar/" + lower + ".yml")) || ac["drag"];
    if (!has_polar) continue;
    const double diff = std::fabs(ac["mtow"].as<double>() - mtow);
    if (expected.empty() || diff < best) {
      expected = t;
      best = diff;
    }
  }
  ASSERT_FALSE(expected.empty());
  const OpenapFolder folder(s.dir());
  const OpenapType t = load_openap_type(folder, "B752");
  ASSERT_TRUE(t.complete) << t.missing;
  EXPECT_EQ(t.drag_source, DragPolarSource::Borrowed);
  EXPECT_EQ(t.drag_from, expected);
  EXPECT_NE(t.drag_rule.find("MTOW"), std::string::npos) << t.drag_rule;
  const OpenapType donor = load_openap_type(folder, expected);
  EXPECT_FLOAT_EQ(t.params.cd0, donor.params.cd0);
  EXPECT_FLOAT_EQ(t.params.k, donor.params.k);
  EXPECT_FLOAT_EQ(t.params.cd0_gear, donor.params.cd0_gear);
  EXPECT_NE(describe_drag_polar(t).find("borrowed from " + expected), std::string::npos) << describe_drag_polar(t);
}

// A folder whose fuel_models.csv has no `default` row: a type without its own row stays
// incomplete and is flown on a flagged surrogate, as before.
TEST(PerformanceRealTypes, NoDefaultRowLeavesSurrogate) {
  ScratchOpenap s;
  const std::string text = testing::read_text(s.path("fuel/fuel_models.csv"));
  const auto at = text.find("\ndefault,");
  ASSERT_NE(at, std::string::npos);
  testing::write_text(s.path("fuel/fuel_models.csv"), text.substr(0, at + 1));
  const OpenapFolder folder(s.dir());
  const OpenapType t = load_openap_type(folder, "B752");
  EXPECT_FALSE(t.complete);
  EXPECT_NE(t.missing.find("default row"), std::string::npos) << t.missing;
  PerformanceCatalog c(s.dir());
  const TypeResolution r = c.resolve("B752");
  EXPECT_TRUE(r.surrogate);
  const TypeModel m = c.model_of("B752");
  EXPECT_TRUE(m.surrogate);
  EXPECT_EQ(m.surrogate_of, r.model_type);
  EXPECT_EQ(m.summary().rfind("full surrogate of " + r.model_type, 0), 0u) << m.summary();
  EXPECT_FALSE(c.resolve("A320").surrogate);
}

TEST(PerformanceRealTypes, IncompleteFolderA320IsListedOnceAsTheBuiltIn) {
  ScratchOpenap s;
  ASSERT_TRUE(s.replace("aircraft/a320.yml", "default: CFM56-5B4", "default: NOPE-5"));
  PerformanceCatalog c(s.dir());
  int a320_rows = 0;
  for (const TypeModel& m : c.type_models()) {
    if (m.type != "A320") continue;
    ++a320_rows;
    EXPECT_FALSE(m.surrogate);
    EXPECT_NE(m.fuel_model.find("built-in"), std::string::npos) << m.fuel_model;
  }
  EXPECT_EQ(a320_rows, 1);
}

TEST(PerformanceRealTypes, ListingWithoutFolderIsTheBuiltInA320) {
  PerformanceCatalog c;
  const std::vector<TypeModel> models = c.type_models();
  ASSERT_EQ(models.size(), 1u);
  EXPECT_EQ(models[0].type, "A320");
  EXPECT_FALSE(models[0].surrogate);
  EXPECT_NE(models[0].summary().find("built-in"), std::string::npos) << models[0].summary();
  const TypeModel b = c.model_of("B738");
  EXPECT_TRUE(b.surrogate);
  EXPECT_EQ(b.surrogate_of, "A320");
  const std::string table = type_models_markdown(c);
  EXPECT_NE(table.find("| A320 |"), std::string::npos) << table;
}

} // namespace
} // namespace tma::performance
