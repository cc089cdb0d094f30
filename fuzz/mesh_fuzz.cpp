// libFuzzer target: see fuzz/harness.h (haze::fuzz::meshFile).
#include "harness.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  haze::fuzz::meshFile(data, size);
  return 0;
}
