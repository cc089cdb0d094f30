// libFuzzer target: see fuzz/harness.h (haze::fuzz::commandLine).
#include <cstdio>

#include "harness.h"

// CLI11 prints help to stdout: keep the fuzzer's output readable.
extern "C" int LLVMFuzzerInitialize(int*, char***) {
  return std::freopen("/dev/null", "w", stdout) ? 0 : 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  haze::fuzz::commandLine(data, size);
  return 0;
}
