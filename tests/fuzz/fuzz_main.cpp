// libFuzzer's entry point for one target, chosen at build time (TMA_FUZZ_TARGET).
#include <cstddef>
#include <cstdint>

#include "fuzz_targets.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return tma::fuzz::TMA_FUZZ_TARGET(data, size);
}
