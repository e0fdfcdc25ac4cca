// A tool's default config file is found at run time, relative to the working folder or the
// executable (issue 17: no absolute path of the build tree baked in), and a miss names the
// file, every folder searched and the option to use instead.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

#include "adapters/config/default_file.hpp"

namespace tma::config {
namespace {

namespace fs = std::filesystem;

class DefaultFileTest : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = fs::path(::testing::TempDir()) / ("default_file_" + std::string(
        ::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(root_);
    fs::create_directories(root_ / "src" / "config" / "service");
    fs::create_directories(root_ / "src" / "build" / "tools" / "tma-plant");
    fs::create_directories(root_ / "run");
  }
  void TearDown() override { fs::remove_all(root_); }
  static void touch(const fs::path& p) {
    fs::create_directories(p.parent_path());
    std::ofstream(p) << "x\n";
  }
  fs::path root_;
};

TEST_F(DefaultFileTest, ABuildTreeInsideTheSourceTreeFindsItsConfig) {
  touch(root_ / "src" / "config" / "service" / "qos.xml");
  const std::string found = find_default_file("config/service/qos.xml", "--qos", (root_ / "run").string(),
                                              (root_ / "src" / "build" / "tools" / "tma-plant").string());
  EXPECT_EQ(found, (root_ / "src" / "config" / "service" / "qos.xml").lexically_normal().string());
}

TEST_F(DefaultFileTest, TheWorkingFolderComesFirst) {
  touch(root_ / "src" / "config" / "service" / "qos.xml");
  touch(root_ / "run" / "config" / "service" / "qos.xml");
  const std::string found = find_default_file("config/service/qos.xml", "--qos", (root_ / "run").string(),
                                              (root_ / "src" / "build" / "tools" / "tma-plant").string());
  EXPECT_EQ(found, (root_ / "run" / "config" / "service" / "qos.xml").lexically_normal().string());
}

TEST_F(DefaultFileTest, AMissNamesTheFileTheFoldersAndTheOption) {
  const std::string exe_dir = (root_ / "src" / "build" / "tools" / "tma-plant").string();
  try {
    find_default_file("config/service/no_such.xml", "--qos", (root_ / "run").string(), exe_dir);
    FAIL() << "no error for a missing default";
  } catch (const std::runtime_error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("config/service/no_such.xml"), std::string::npos) << what;
    EXPECT_NE(what.find("--qos"), std::string::npos) << what;
    EXPECT_NE(what.find((root_ / "run").string()), std::string::npos) << what;
    EXPECT_NE(what.find(exe_dir), std::string::npos) << what;
    EXPECT_NE(what.find((root_ / "src").string() + ","), std::string::npos) << what;  // a folder above it
  }
}

TEST_F(DefaultFileTest, FoldersAreTheWorkingFolderThenTheExecutablesAndEachAbove) {
  const auto folders = default_file_folders("/w", "/a/b/c");
  const std::vector<std::string> expected{"/w", "/a/b/c", "/a/b", "/a", "/"};
  EXPECT_EQ(folders, expected);
}

TEST(DefaultFile, ThisTestFindsTheProjectsQosFileFromItsOwnExecutable) {
  // The suite's build folder lies inside the source tree (scripts/build.sh), so the running
  // test binary finds the real file from its own location, whatever the working folder.
  const std::string found = find_default_file("config/service/qos.xml", "--qos", "/nonexistent", executable_dir());
  EXPECT_TRUE(fs::equivalent(found, fs::path(TMA_SOURCE_DIR) / "config" / "service" / "qos.xml")) << found;
}

}  // namespace
}  // namespace tma::config
