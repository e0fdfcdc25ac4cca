// Strict configuration: a misspelt key or an out-of-range value fails with a message that
// names the file, the key and what is allowed; the committed configs all load.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include <unistd.h>

#include "adapters/config/airport_config.hpp"
#include "adapters/config/scenario_config.hpp"
#include "adapters/config/solver_config.hpp"
#include "core/entry_states.hpp"
#include "core/performance.hpp"

namespace tma::config {
namespace {

namespace fs = std::filesystem;

class ConfigTest : public ::testing::Test {
 protected:
  fs::path dir = fs::temp_directory_path() / ("tma_config_test_" + std::to_string(::getpid()));
  void SetUp() override { fs::create_directories(dir); }
  void TearDown() override { fs::remove_all(dir); }
  std::string write(const std::string& name, const std::string& text) {
    const fs::path p = dir / name;
    std::ofstream(p) << text;
    return p.string();
  }
  /// The message of the ConfigError that loading `path` throws.
  template <class F>
  std::string error_of(F&& load) {
    try {
      load();
    } catch (const ConfigError& e) {
      return e.what();
    }
    ADD_FAILURE() << "no ConfigError";
    return {};
  }
};

TEST_F(ConfigTest, MisspeltKeyIsNamedWithItsFile) {
  const std::string path = write("solver.yaml", "smc:\n  particels: 100\n");
  const std::string msg = error_of([&] { load_solver_config(path); });
  EXPECT_NE(msg.find(path), std::string::npos) << msg;
  EXPECT_NE(msg.find("smc.particels"), std::string::npos) << msg;
  EXPECT_NE(msg.find("unknown key"), std::string::npos) << msg;
  EXPECT_NE(msg.find("particles"), std::string::npos) << msg;  // lists the known keys
}

TEST_F(ConfigTest, OutOfRangeValueNamesKeyAndRange) {
  const std::string path = write("solver.yaml", "mpc:\n  horizon: 0\n");
  const std::string msg = error_of([&] { load_solver_config(path); });
  EXPECT_NE(msg.find(path), std::string::npos) << msg;
  EXPECT_NE(msg.find("mpc.horizon"), std::string::npos) << msg;
  EXPECT_NE(msg.find("[1, 32]"), std::string::npos) << msg;
}

// A schedule whose sample count at J_max is beyond an int (rate 0.25: 3.6e11 at J = 100) is
// the key's error, not an undefined cast (found by scripts/fuzz.sh, solver_yaml).
TEST_F(ConfigTest, AScheduleBeyondItsSampleLimitNamesTheKey) {
  for (const char* rate : {"0.25", "1"}) {
    const std::string path =
        write("solver.yaml", std::string("smc:\n  iterations: 100\n  schedule: {base: 3, scale: 5, rate: ") + rate + "}\n");
    const std::string msg = error_of([&] { load_solver_config(path); });
    EXPECT_NE(msg.find("smc.schedule"), std::string::npos) << msg;
    EXPECT_NE(msg.find("65,535"), std::string::npos) << msg;
  }
  SampleSchedule huge{3.0, 5.0, 1.0};
  EXPECT_EQ(huge.samples(10000), SampleSchedule::kMaxSamples);
  EXPECT_EQ(SampleSchedule{}.samples(100), 745);  // the report's at J_max = 100
}

// The landing sequence flies its delays as stretched paths: asked of a profile without them
// (in the file or on a command line) it is an error that says so, not a setting that does
// nothing; out of range, the key and its range.
TEST_F(ConfigTest, TheLandingSequenceNeedsPathStretchingAndNamesItsKeys) {
  const std::string no_stretch = write("seq.yaml", "sequencing: {enabled: true}\n");
  std::string msg = error_of([&] { load_solver_config(no_stretch); });
  EXPECT_NE(msg.find("sequencing.enabled"), std::string::npos) << msg;
  EXPECT_NE(msg.find("stretch_max_m"), std::string::npos) << msg;
  SolverConfig plain;
  SolverOverrides on;
  on.sequencing = true;
  try {
    apply_solver_overrides(on, plain);
    ADD_FAILURE() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("--sequencing on"), std::string::npos) << e.what();
  }
  msg = error_of([&] { load_solver_config(write("seq2.yaml", "sequencing: {spacing_buffer: 3}\n")); });
  EXPECT_NE(msg.find("sequencing.spacing_buffer"), std::string::npos) << msg;
  const SolverConfig test = load_solver_config(std::string(TMA_SOURCE_DIR) + "/config/solver/test.yaml");
  SolverConfig with = test;
  apply_solver_overrides(on, with);
  EXPECT_TRUE(with.sequencing.enabled);
}

TEST_F(ConfigTest, TheFinalSelectionAndPairCullingKeysLoadAndNameTheirChoices) {
  const SolverConfig report = load_solver_config(std::string(TMA_SOURCE_DIR) + "/config/solver/report.yaml");
  EXPECT_EQ(report.smc.final_selection, FinalSelection::LastIteration);
  EXPECT_TRUE(report.model.separation.cull_distant_pairs);
  const SolverConfig best = load_solver_config(write(
      "best.yaml",
      "smc: {final_selection: best_of_iterations, incumbent_min_samples: 20, stop_after_stalled_iterations: 7}\n"
      "model: {separation: {cull_distant_pairs: false}}\n"));
  EXPECT_EQ(best.smc.final_selection, FinalSelection::BestOfIterations);
  EXPECT_EQ(best.smc.incumbent_min_samples, 20);
  EXPECT_EQ(best.smc.stop_after_stalled_iterations, 7);
  EXPECT_FALSE(best.model.separation.cull_distant_pairs);
  std::string msg = error_of([&] { load_solver_config(write("bad.yaml", "smc: {final_selection: mean}\n")); });
  EXPECT_NE(msg.find("smc.final_selection"), std::string::npos) << msg;
  EXPECT_NE(msg.find("best_of_iterations"), std::string::npos) << msg;
  msg = error_of([&] { load_solver_config(write("bad2.yaml", "smc: {final_selection_samples: 0}\n")); });
  EXPECT_NE(msg.find("smc.final_selection_samples"), std::string::npos) << msg;
}

TEST_F(ConfigTest, WrongTypesAndBadChoicesAreErrors) {
  EXPECT_NE(error_of([&] { load_solver_config(write("a.yaml", "smc: {particles: many}\n")); }).find("not an integer"),
            std::string::npos);
  EXPECT_NE(error_of([&] { load_solver_config(write("b.yaml", "backend: gpu\n")); }).find("auto, cpu, cuda"),
            std::string::npos);
  EXPECT_NE(error_of([&] { load_solver_config(write("c.yaml", "model: {weights: {departure: {bearing: 0.9}}}\n")); })
                .find("sum to 1"),
            std::string::npos);
  EXPECT_NE(error_of([&] { load_solver_config(dir.string() + "/missing.yaml"); }).find("cannot open"), std::string::npos);
  EXPECT_NE(error_of([&] { load_solver_config(write("d.yaml", "smc: [1, 2\n")); }).find("not valid YAML"),
            std::string::npos);
}

// The GPU's disturbance generator is a solver key: philox (default) or xorwow, passed on to
// the backend request; anything else names the choices.
TEST_F(ConfigTest, CudaDisturbanceGeneratorIsAChoice) {
  EXPECT_FALSE(backend_request(load_solver_config(write("p.yaml", "backend: auto\n"))).cuda_xorwow);
  EXPECT_TRUE(backend_request(load_solver_config(write("x.yaml", "cuda_disturbances: xorwow\n"))).cuda_xorwow);
  const std::string msg = error_of([&] { load_solver_config(write("m.yaml", "cuda_disturbances: mt19937\n")); });
  EXPECT_NE(msg.find("cuda_disturbances"), std::string::npos) << msg;
  EXPECT_NE(msg.find("philox, xorwow"), std::string::npos) << msg;
}

TEST_F(ConfigTest, AirportRunwayInUseMustExist) {
  const std::string path = write("ap.yaml",
                                 "name: X\nrunways:\n  - {name: '09', threshold_x_m: 0, threshold_y_m: 0, "
                                 "landing_heading_deg: 90}\narrival_runway: '27'\n");
  const std::string msg = error_of([&] { load_airport_config(path); });
  EXPECT_NE(msg.find("arrival_runway"), std::string::npos) << msg;
  EXPECT_NE(msg.find("09"), std::string::npos) << msg;
}

TEST_F(ConfigTest, PathStretchSettingsLoadAndOutOfRangeOnesAreNamed) {
  const SolverConfig c = load_solver_config(
      write("s.yaml", "model: {flow_field: {kind: intercept, stretch_max_m: 25000, stretch_tolerance_m: 150}}\n"));
  EXPECT_EQ(c.model.flow.stretch_max_m, 25000.0f);
  EXPECT_EQ(c.model.flow.stretch_tolerance_m, 150.0f);
  const std::string msg =
      error_of([&] { load_solver_config(write("t.yaml", "model: {flow_field: {stretch_step_m: 10}}\n")); });
  EXPECT_NE(msg.find("model.flow_field.stretch_step_m"), std::string::npos) << msg;
  EXPECT_NE(msg.find("[100, 10000]"), std::string::npos) << msg;
}

TEST_F(ConfigTest, AnArrivalsEntryAltitudeOverridesItsProfileHeight) {
  write("ap.yaml", "name: X\nrunways:\n  - {name: '27', threshold_x_m: 0, threshold_y_m: 0, landing_heading_deg: 270}\n");
  auto resolve = [](const std::string&) { return 0; };
  const PerformanceParams a320 = a320_performance();
  auto lookup = [&](int) -> const PerformanceParams& { return a320; };
  const std::string path = write("hi.yaml",
                                 "name: s\nairport: ap.yaml\naircraft:\n"
                                 "  - {id: A, role: arrival, entry_bearing_deg: 90, entry_altitude_m: 3200}\n");
  EXPECT_EQ(load_scenario_config(path, ModelSettings{}, resolve, lookup).scenario.aircraft.at(0).initial.z_m, 3200.0f);
  const std::string bad = write("lo.yaml",
                                "name: s\nairport: ap.yaml\naircraft:\n"
                                "  - {id: A, role: arrival, entry_bearing_deg: 90, entry_altitude_m: 50}\n");
  const std::string msg = error_of([&] { load_scenario_config(bad, ModelSettings{}, resolve, lookup); });
  EXPECT_NE(msg.find("aircraft[0].entry_altitude_m"), std::string::npos) << msg;
}

// The report's low-fuel arrival: entry_fuel_kg sets the entry mass to OEW plus that fuel;
// more than MTOW less OEW, under 1 kg, or given beside initial.mass_kg is an error.
TEST_F(ConfigTest, AnArrivalsEntryFuelSetsItsMassAboveOew) {
  write("ap.yaml", "name: X\nrunways:\n  - {name: '27', threshold_x_m: 0, threshold_y_m: 0, landing_heading_deg: 270}\n");
  auto resolve = [](const std::string&) { return 0; };
  const PerformanceParams a320 = a320_performance();
  auto lookup = [&](int) -> const PerformanceParams& { return a320; };
  auto load = [&](const std::string& name, const std::string& entry) {
    return load_scenario_config(write(name, "name: s\nairport: ap.yaml\naircraft:\n  - " + entry + "\n"),
                                ModelSettings{}, resolve, lookup);
  };
  const ScenarioConfig low = load("low.yaml", "{id: A, role: arrival, entry_bearing_deg: 90, entry_fuel_kg: 250}");
  EXPECT_EQ(low.scenario.aircraft.at(0).initial.mass_kg, a320.oew_kg + 250.0f);
  const ScenarioConfig plain = load("plain.yaml", "{id: A, role: arrival, entry_bearing_deg: 90}");
  EXPECT_EQ(plain.scenario.aircraft.at(0).initial.mass_kg, arrival_mass_kg(a320));
  const ScenarioConfig dep = load("dep.yaml", "{id: D, role: departure, desired_bearing_deg: 0, entry_fuel_kg: 9000}");
  EXPECT_EQ(dep.scenario.aircraft.at(0).initial.mass_kg, a320.oew_kg + 9000.0f);

  const std::string too_much =
      error_of([&] { load("much.yaml", "{id: A, role: arrival, entry_bearing_deg: 90, entry_fuel_kg: 40000}"); });
  EXPECT_NE(too_much.find("aircraft[0].entry_fuel_kg"), std::string::npos) << too_much;
  EXPECT_NE(too_much.find("MTOW less OEW (" + std::to_string(static_cast<long long>(a320.mtow_kg - a320.oew_kg)) +
                          " kg)"),
            std::string::npos)
      << too_much;
  const std::string none =
      error_of([&] { load("none.yaml", "{id: A, role: arrival, entry_bearing_deg: 90, entry_fuel_kg: 0}"); });
  EXPECT_NE(none.find("aircraft[0].entry_fuel_kg"), std::string::npos) << none;
  const std::string twice = error_of([&] {
    load("twice.yaml",
         "{id: A, role: arrival, entry_fuel_kg: 300, initial: {x_m: 20000, y_m: 0, z_m: 1500, tas_mps: 120, "
         "heading_deg: 270, mass_kg: 60000}}");
  });
  EXPECT_NE(twice.find("give the entry mass once"), std::string::npos) << twice;
}

TEST_F(ConfigTest, ScenarioAircraftErrorsNameTheListEntry) {
  write("ap.yaml", "name: X\nrunways:\n  - {name: '27', threshold_x_m: 0, threshold_y_m: 0, landing_heading_deg: 270}\n");
  const std::string path = write("sc.yaml",
                                 "name: s\nairport: ap.yaml\naircraft:\n  - {id: A, role: arrival, entry_bearing_deg: 90}\n"
                                 "  - {id: B, role: departure, desired_bearing_deg: 400}\n");
  auto resolve = [](const std::string&) { return 0; };
  const PerformanceParams a320 = a320_performance();
  auto lookup = [&](int) -> const PerformanceParams& { return a320; };
  const std::string msg = error_of([&] { load_scenario_config(path, ModelSettings{}, resolve, lookup); });
  EXPECT_NE(msg.find("aircraft[1].desired_bearing_deg"), std::string::npos) << msg;
  EXPECT_NE(msg.find("[0, 360]"), std::string::npos) << msg;
}

TEST(CommittedConfigs, AllLoad) {
  const fs::path root = fs::path(TMA_SOURCE_DIR) / "config";
  for (const auto& e : fs::directory_iterator(root / "solver")) {
    EXPECT_NO_THROW(load_solver_config(e.path().string())) << e.path();
  }
  const PerformanceParams a320 = a320_performance();
  auto resolve = [](const std::string&) { return 0; };
  auto lookup = [&](int) -> const PerformanceParams& { return a320; };
  int scenarios = 0;
  for (const auto& e : fs::directory_iterator(root / "scenarios")) {
    EXPECT_NO_THROW(load_scenario_config(e.path().string(), ModelSettings{}, resolve, lookup)) << e.path();
    ++scenarios;
  }
  EXPECT_GE(scenarios, 6);
}

}  // namespace
}  // namespace tma::config
