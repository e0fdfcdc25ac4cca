// Every committed fuzz input (tests/fuzz/corpus/<target>/: the seeds scripts/fuzz.sh starts
// from and each input that once crashed a reader) goes through its target in the ordinary
// suite: a reader change that brings a crash back fails here, without libFuzzer.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "fuzz_targets.hpp"

namespace tma::fuzz {
namespace {

namespace fs = std::filesystem;

TEST(FuzzCorpus, EveryCommittedInputEndsInAResultOrAClearError) {
  const fs::path corpus = fs::path(TMA_SOURCE_DIR) / "tests/fuzz/corpus";
  for (const Target& t : targets()) {
    int inputs = 0;
    for (const auto& entry : fs::directory_iterator(corpus / t.name)) {
      std::ifstream in(entry.path(), std::ios::binary);
      const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
      SCOPED_TRACE(entry.path().string());
      EXPECT_EQ(t.run(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size()), 0);
      ++inputs;
    }
    EXPECT_GT(inputs, 0) << "no corpus for " << t.name;
  }
  remove_scratch_files();
}

}  // namespace
}  // namespace tma::fuzz
