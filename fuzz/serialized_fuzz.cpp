// libFuzzer target: see fuzz/harness.h (haze::fuzz::serializedFile).
#include "harness.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  haze::fuzz::serializedFile(data, size);
  return 0;
}
