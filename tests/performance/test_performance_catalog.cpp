// Type resolution (SPEC "Unknown aircraft types"): own data, else OpenAP synonym, else the
// nearest type by MTOW, else the A320; every borrowed record is flagged.
#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <string>

#include "adapters/performance/openap_loader.hpp"
#include "core/performance.hpp"
#include "openap_test_data.hpp"

namespace tma::performance {
namespace {

using testing::openap_dir;

const PerformanceParams& row_of(const PerformanceCatalog& c, const TypeResolution& r) {
  return c.table().at(static_cast<std::size_t>(r.index));
}

TEST(PerformanceCatalog, BuiltInA320WithoutFolder) {
  PerformanceCatalog c;
  const TypeResolution r = c.resolve("A320");
  EXPECT_FALSE(r.surrogate);
  EXPECT_EQ(r.model_type, "A320");
  EXPECT_EQ(r.requested_type, "A320");
  EXPECT_TRUE(r.reason.empty());
  ASSERT_EQ(c.table().size(), 1u);
  EXPECT_FALSE(row_of(c, r).surrogate);
  EXPECT_FLOAT_EQ(row_of(c, r).mtow_kg, a320_performance().mtow_kg);

  const TypeResolution b = c.resolve("B738");  // no folder: the A320 stands in, flagged
  EXPECT_TRUE(b.surrogate);
  EXPECT_EQ(b.model_type, "A320");
  EXPECT_FALSE(b.reason.empty());
  EXPECT_TRUE(row_of(c, b).surrogate);
  EXPECT_NE(b.index, r.index);
}

TEST(PerformanceCatalog, ExactTypesCaseInsensitiveLoadedOnce) {
  PerformanceCatalog c(openap_dir());
  const TypeResolution a = c.resolve("b738");
  const TypeResolution b = c.resolve(" B738");
  const TypeResolution e = c.resolve("E190");
  EXPECT_FALSE(a.surrogate);
  EXPECT_EQ(a.model_type, "B738");
  EXPECT_EQ(a.index, b.index);
  EXPECT_FALSE(e.surrogate);
  EXPECT_NE(e.index, a.index);
  EXPECT_EQ(c.table().size(), 2u);
  EXPECT_EQ(c.table_types().at(static_cast<std::size_t>(a.index)), "B738");
  EXPECT_FALSE(row_of(c, a).surrogate);
  EXPECT_FLOAT_EQ(row_of(c, a).mtow_kg, 79000);
  EXPECT_FLOAT_EQ(row_of(c, e).mtow_kg, 50300);
  // CRJ9 is in the synonym table (-> E75L) but has its own data: it is used as is.
  EXPECT_FALSE(c.resolve("CRJ9").surrogate);
}

TEST(PerformanceCatalog, UnknownTypesGiveFlaggedA320) {
  PerformanceCatalog c(openap_dir());
  for (const char* type : {"ZZZZ", "C172", ""}) {
    const TypeResolution r = c.resolve(type);
    EXPECT_TRUE(r.surrogate) << type;
    EXPECT_EQ(r.model_type, "A320") << type;
    EXPECT_EQ(r.requested_type, type);
    EXPECT_NE(r.reason.find("A320"), std::string::npos) << r.reason;
    EXPECT_TRUE(row_of(c, r).surrogate);
  }
  // All three share one surrogate A320 row; the exact A320 has its own, unflagged.
  const TypeResolution exact = c.resolve("A320");
  EXPECT_FALSE(exact.surrogate);
  EXPECT_FALSE(row_of(c, exact).surrogate);
  EXPECT_EQ(c.table().size(), 2u);
}

TEST(PerformanceCatalog, SynonymsResolveFlagged) {
  PerformanceCatalog c(openap_dir());
  // aircraft/_synonym.csv: e290,e190 (no aircraft file for E290).
  const TypeResolution r = c.resolve("e290");
  EXPECT_TRUE(r.surrogate);
  EXPECT_EQ(r.model_type, "E190");
  EXPECT_NE(r.reason.find("synonym E190"), std::string::npos) << r.reason;
  EXPECT_TRUE(row_of(c, r).surrogate);
  EXPECT_FLOAT_EQ(row_of(c, r).mtow_kg, 50300);
  // b733,b734: B734 has data (the default fuel row, issue 16) -> B734, flagged.
  const TypeResolution b = c.resolve("B733");
  EXPECT_TRUE(b.surrogate);
  EXPECT_EQ(b.model_type, "B734");
  EXPECT_NE(b.reason.find("synonym B734"), std::string::npos) << b.reason;
  EXPECT_TRUE(row_of(c, b).surrogate);
}

TEST(PerformanceCatalog, SynonymWithoutDataFallsBackToA320) {
  // A scratch copy where B734's engine is nowhere: B733 -> B734 has no data either, and
  // B733's MTOW is unknown -> the A320.
  testing::ScratchOpenap s;
  ASSERT_TRUE(s.replace("aircraft/b734.yml", "default: CFM56-3B-2", "default: NOPE-3"));
  PerformanceCatalog c(s.dir());
  const TypeResolution b = c.resolve("B733");
  EXPECT_TRUE(b.surrogate);
  EXPECT_EQ(b.model_type, "A320");
  EXPECT_NE(b.reason.find("B734"), std::string::npos) << b.reason;
}

// The type with data whose MTOW is nearest `mtow_kg`, ties to the first name: worked out
// from whatever data set the catalog loaded, so the test holds for any OpenAP folder.
std::string nearest_type_with_data(const PerformanceCatalog& c, double mtow_kg) {
  std::string best;
  double best_diff = 0;
  for (const std::string& t : c.types_with_data()) {
    const double diff = std::fabs(static_cast<double>(c.find(t)->mtow_kg) - mtow_kg);
    if (best.empty() || diff < best_diff) {
      best = t;
      best_diff = diff;
    }
  }
  return best;
}

TEST(PerformanceCatalog, NearestByMtow) {
  PerformanceCatalog c(openap_dir());
  ASSERT_GE(c.types_with_data().size(), 2u);
  // A hint is used when the type has no file: 50 t -> the type nearest 50 t; 1.1 t -> the
  // lightest type with data.
  const TypeResolution z = c.resolve("ZZZZ", 50000.0);
  EXPECT_TRUE(z.surrogate);
  EXPECT_EQ(z.model_type, nearest_type_with_data(c, 50000.0));
  EXPECT_NE(z.reason.find("MTOW"), std::string::npos) << z.reason;
  std::string lightest;
  for (const std::string& t : c.types_with_data()) {
    if (lightest.empty() || c.find(t)->mtow_kg < c.find(lightest)->mtow_kg) lightest = t;
  }
  EXPECT_EQ(c.resolve("C172", 1100.0).model_type, lightest);
  // The nearest type changes with the hint: a 400 t hint gets the heaviest type's
  // neighbourhood, not the 50 t answer (unless the data set has one type only).
  EXPECT_EQ(c.resolve("ZZZY", 400000.0).model_type, nearest_type_with_data(c, 400000.0));
  // A type with an aircraft file but no complete data (here a copy of the folder's first
  // type whose engine is nowhere): its nearest type by the file's MTOW, which wins over a hint.
  testing::ScratchOpenap s;
  const std::vector<std::string> files = OpenapFolder(s.dir()).aircraft_types();
  ASSERT_FALSE(files.empty());
  std::string lower = files.front();
  for (char& ch : lower) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
  std::string text = testing::read_text(s.path("aircraft/" + lower + ".yml"));
  const std::size_t eng = text.find("\nengine:");
  ASSERT_NE(eng, std::string::npos);
  const std::size_t def = text.find("default:", eng);
  ASSERT_NE(def, std::string::npos);
  text.replace(def, text.find('\n', def) - def, "default: NOPE-0");
  testing::write_text(s.path("aircraft/zz0x.yml"), text);
  PerformanceCatalog cs(s.dir());
  const TypeResolution a = cs.resolve("ZZ0X", 1.0);
  EXPECT_TRUE(a.surrogate);
  const std::size_t from = a.reason.find("MTOW (");
  ASSERT_NE(from, std::string::npos) << a.reason;
  const double file_tonnes = std::stod(a.reason.substr(from + 6));
  EXPECT_GT(file_tonnes, 0.5) << "the file's MTOW, not the 1 kg hint: " << a.reason;
  EXPECT_NE(a.reason.find("from aircraft file"), std::string::npos) << a.reason;
  EXPECT_EQ(a.model_type, nearest_type_with_data(cs, file_tonnes * 1000.0)) << a.reason;
  EXPECT_TRUE(row_of(cs, a).surrogate);
  // Bad hints are ignored.
  EXPECT_EQ(c.resolve("ZZZZ", -5.0).model_type, "A320");
  EXPECT_EQ(c.resolve("ZZZZ", std::nan("")).model_type, "A320");
}

TEST(PerformanceCatalog, TypesWithData) {
  PerformanceCatalog c(openap_dir());
  const auto types = c.types_with_data();
  for (const char* t : {"A319", "A320", "A321", "B737", "B738", "B739", "CRJ9", "E190", "E195", "E75L"}) {
    EXPECT_NE(std::find(types.begin(), types.end(), t), types.end()) << t;
  }
  for (const char* t : {"A19N", "A20N", "A21N", "B752", "B77W"}) {  // the default fuel row (issue 16)
    EXPECT_NE(std::find(types.begin(), types.end(), t), types.end()) << t;
  }
  ASSERT_NE(c.find("a320"), nullptr);
  EXPECT_EQ(c.find("ZZZZ"), nullptr);
}

} // namespace
} // namespace tma::performance
