// libFuzzer target: see fuzz/harness.h (haze::fuzz::volFile).
#include "harness.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  haze::fuzz::volFile(data, size);
  return 0;
}
