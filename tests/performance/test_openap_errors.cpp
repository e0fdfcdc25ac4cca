// Corrupt OpenAP data gives an error naming the file and the field; missing rows give a
// surrogate, never a crash. Each test corrupts a scratch copy of the shared folder.
#include <gtest/gtest.h>

#include <functional>

#include "adapters/performance/openap_loader.hpp"
#include "openap_test_data.hpp"

namespace tma::performance {
namespace {

using testing::ScratchOpenap;

/// The message of the PerformanceDataError that building a catalogue raises ("" if none).
std::string catalogue_error(const std::string& dir) {
  try {
    PerformanceCatalog c(dir);
  } catch (const PerformanceDataError& e) {
    return e.what();
  } catch (const std::exception& e) {
    return std::string("wrong exception type: ") + e.what();
  }
  return "";
}

void expect_mentions(const std::string& message, const std::vector<std::string>& words) {
  ASSERT_FALSE(message.empty()) << "no error raised";
  for (const auto& w : words) EXPECT_NE(message.find(w), std::string::npos) << "'" << w << "' not in: " << message;
}

TEST(PerformanceOpenapErrors, BrokenYamlNamesFileAndLine) {
  ScratchOpenap s;
  ASSERT_TRUE(s.replace("aircraft/b738.yml", "mtow: 79000", "mtow: [79000"));
  expect_mentions(catalogue_error(s.dir()), {"b738.yml", "not valid YAML", "line"});
}

TEST(PerformanceOpenapErrors, NullFieldNamesFileAndKey) {
  ScratchOpenap s;
  ASSERT_TRUE(s.replace("aircraft/e190.yml", "area: 92.5", "area: null"));
  expect_mentions(catalogue_error(s.dir()), {"e190.yml", "wing.area", "missing or null"});
}

TEST(PerformanceOpenapErrors, OutOfRangeFieldNamesRange) {
  ScratchOpenap s;
  ASSERT_TRUE(s.replace("dragpolar/a320.yml", "0.018", "-0.018"));
  expect_mentions(catalogue_error(s.dir()), {"dragpolar/a320.yml", "clean.cd0", "out of range"});
}

TEST(PerformanceOpenapErrors, NonNumberNamesField) {
  ScratchOpenap s;
  ASSERT_TRUE(s.replace("aircraft/a320.yml", "oew: 42600", "oew: heavy"));
  expect_mentions(catalogue_error(s.dir()), {"a320.yml", "oew", "not a number"});
}

TEST(PerformanceOpenapErrors, MissingCsvColumnNamesFileAndColumn) {
  ScratchOpenap s;
  ASSERT_TRUE(s.replace("fuel/fuel_models.csv", "typecode,engine_type,c1,c2,c3", "typecode,engine_type,c1,cc2,c3"));
  expect_mentions(catalogue_error(s.dir()), {"fuel_models.csv", "'c2'", "missing column"});
}

TEST(PerformanceOpenapErrors, MissingEngineColumnNamesFile) {
  ScratchOpenap s;
  ASSERT_TRUE(s.replace("engine/engines.csv", ",bpr,", ",bypass,"));
  expect_mentions(catalogue_error(s.dir()), {"engines.csv", "'bpr'"});
}

TEST(PerformanceOpenapErrors, BadCellInUsedRowNamesLineAndColumn) {
  ScratchOpenap s;
  // The CFM56-5B4 row (A320 default engine): blank bypass ratio.
  ASSERT_TRUE(s.replace("engine/engines.csv", "CFM56-5B4,CFM International,TF,5.9,", "CFM56-5B4,CFM International,TF,,"));
  expect_mentions(catalogue_error(s.dir()), {"engines.csv", "column bpr", "line", "blank"});
}

TEST(PerformanceOpenapErrors, ShortCsvRowNamesLine) {
  ScratchOpenap s;
  ASSERT_TRUE(s.replace("fuel/fuel_models.csv", "A320,CFM56-5B4/P,1.0453208160586924,", "A320,CFM56-5B4/P\n"));
  expect_mentions(catalogue_error(s.dir()), {"fuel_models.csv", "line 4", "cells"});
}

TEST(PerformanceOpenapErrors, MissingFolderOrFile) {
  expect_mentions(catalogue_error("/nonexistent/openap"), {"/nonexistent/openap", "not a folder"});
  ScratchOpenap s;
  std::filesystem::remove(s.path("fuel/fuel_models.csv"));
  expect_mentions(catalogue_error(s.dir()), {"fuel_models.csv", "cannot open"});
}

TEST(PerformanceOpenapErrors, ImplausibleRecordNamesFile) {
  ScratchOpenap s;
  ASSERT_TRUE(s.replace("aircraft/b737.yml", "oew: 37600", "oew: 80000"));  // above its MTOW
  expect_mentions(catalogue_error(s.dir()), {"b737.yml", "OEW < MTOW"});
}

TEST(PerformanceOpenapErrors, TypeWithUnknownEngineIsSurrogateNotCrash) {
  ScratchOpenap s;
  // A new type only in aircraft/: its engine is nowhere (and it has no fuel model of its
  // own, so the default row would need that engine's take-off fuel flow).
  std::string text = testing::read_text(s.path("aircraft/a320.yml"));
  const auto at = text.find("default: CFM56-5B4");
  ASSERT_NE(at, std::string::npos);
  text.replace(at, 18, "default: NOPE-1");
  testing::write_text(s.path("aircraft/x320.yml"), text);
  // And a known type whose default engine row is removed.
  ASSERT_TRUE(s.replace("aircraft/e195.yml", "default: CF34-10E5", "default: CF34-99"));

  PerformanceCatalog c(s.dir());
  const TypeResolution x = c.resolve("X320");
  EXPECT_TRUE(x.surrogate);
  EXPECT_EQ(x.model_type, "A320");  // nearest by its file's MTOW (78 t)
  EXPECT_NE(x.reason.find("NOPE-1"), std::string::npos) << x.reason;
  EXPECT_TRUE(c.table()[static_cast<std::size_t>(x.index)].surrogate);

  const TypeResolution e = c.resolve("E195");
  EXPECT_TRUE(e.surrogate);
  EXPECT_EQ(e.model_type, "E190");  // 50.79 t -> 50.3 t
  EXPECT_NE(e.reason.find("CF34-99"), std::string::npos) << e.reason;
}

} // namespace
} // namespace tma::performance
