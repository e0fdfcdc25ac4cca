// The page in a real browser: Debian's headless Chromium, driven by playwright-core
// (tests/display/browser/check_display.mjs), against tma-display playing back the small
// committed runs in tests/display/data (tma-sim, test solver profile). Skips, saying why,
// only when node or chromium is missing; without the npm package (scripts/install-deps.sh
// runs npm ci) it fails and says so.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <string>

namespace {

const std::string kSource = TMA_SOURCE_DIR;
const std::string kScript = kSource + "/tests/display/browser/check_display.mjs";

std::string chromium_path() {
  const char* env = std::getenv("TMA_CHROMIUM");
  return env && *env ? env : "/usr/bin/chromium";
}

/// Empty when the browser test can run; otherwise why not (a skip: the machine has no
/// browser or no node).
std::string missing_tool() {
  if (std::system("command -v node > /dev/null 2>&1") != 0) return "node is not on PATH (Node.js 18+ runs the browser test)";
  if (!std::filesystem::exists(chromium_path())) {
    return chromium_path() + " not found (Debian package chromium, or set TMA_CHROMIUM)";
  }
  return "";
}

/// With node and a browser, a missing npm package is a setup error, not a skip.
bool playwright_installed() {
  return std::filesystem::exists(kSource + "/tests/display/browser/node_modules/playwright-core");
}
const char* const kNoPlaywright =
    "playwright-core is not installed: run scripts/install-deps.sh (npm ci in tests/display/browser)";

/// Runs the script on one committed run; its output goes to the test's log.
int check(const std::string& run, const std::string& scenario, const std::string& out, const std::string& extra) {
  const std::string cmd = "node '" + kScript + "' --display '" + std::string(TMA_DISPLAY_BIN) + "' --run '" + kSource +
                          "/tests/display/data/" + run + "' --scenario '" + kSource + "/config/scenarios/" + scenario +
                          "' --solver '" + kSource + "/config/solver/test.yaml' --chromium '" + chromium_path() +
                          "' --out '" + std::string(TMA_BROWSER_OUT) + "/" + out + "' " + extra + " 2>&1";
  std::cout << cmd << std::endl;
  return std::system(cmd.c_str());
}

TEST(DisplayBrowser, HeadOnPairDrawsAConflictLine) {
  const std::string why = missing_tool();
  if (!why.empty()) GTEST_SKIP() << "browser test skipped: " << why;
  if (!playwright_installed()) FAIL() << kNoPlaywright;
  // 10 s steps at 20x: 0.5 s an update; the pair is in conflict from the first updates.
  // Every update drawn is checked here, at the 20x.
  EXPECT_EQ(check("head_on", "head_on.yaml", "head_on",
                  "--rate 20 --watch-s 6 --min-updates 8 --all-drawn 1 --expect-conflict WEST,EAST"),
            0);
}

TEST(DisplayBrowser, MixedScenarioAircraftAndStatusFollowTheRun) {
  const std::string why = missing_tool();
  if (!why.empty()) GTEST_SKIP() << "browser test skipped: " << why;
  if (!playwright_installed()) FAIL() << kNoPlaywright;
  // 133 steps at 100x: 0.1 s an update, aircraft joining and leaving; 10 s watched.
  EXPECT_EQ(check("mixed", "mixed.yaml", "mixed", "--rate 100 --watch-s 10 --min-updates 40 --shot-min-aircraft 8"), 0);
}

/// Runs a live check (tma-advisord, tma-plant and tma-display over DDS) on its own domain.
int check_live(const std::string& script, int domain, const std::string& out) {
  const std::string cmd = "node '" + kSource + "/tests/display/browser/" + script + "' --display '" +
                          std::string(TMA_DISPLAY_BIN) + "' --advisord '" + std::string(TMA_ADVISORD_BIN) +
                          "' --plant '" + std::string(TMA_PLANT_BIN) + "' --source '" + kSource +
                          "' --domain " + std::to_string(domain) + " --chromium '" + chromium_path() + "' --out '" +
                          std::string(TMA_BROWSER_OUT) + "/" + out + "' 2>&1";
  std::cout << cmd << std::endl;
  return std::system(cmd.c_str());
}

TEST(DisplayBrowser, LiveServiceAndPlantOverDdsWithAServiceRestart) {
  const std::string why = missing_tool();
  if (!why.empty()) GTEST_SKIP() << "browser test skipped: " << why;
  if (!playwright_installed()) FAIL() << kNoPlaywright;
  // tma-advisord and tma-plant on DDS domain 142 (config/service/test, short mixed scenario,
  // 20x), the service killed and started again mid-run (check_live.mjs says what it checks).
  EXPECT_EQ(check_live("check_live.mjs", 142, "live"), 0);
}

TEST(DisplayBrowser, LiveDataBlocksShowThePlantsAdvisoriesAndTheServicesConflictIsDrawn) {
  const std::string why = missing_tool();
  if (!why.empty()) GTEST_SKIP() << "browser test skipped: " << why;
  if (!playwright_installed()) FAIL() << kNoPlaywright;
  // The head-on pair 8 km apart on DDS domain 150 (config/service/test/head_on.yaml, 20x):
  // the service's predicted conflict drawn between them, and every data block shown against
  // the advisory the plant flew by at that update (check_live_advice.mjs).
  EXPECT_EQ(check_live("check_live_advice.mjs", 150, "live_advice"), 0);
}

}  // namespace
