// libFuzzer target: see fuzz/harness.h (haze::fuzz::sceneFile).
#include "harness.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  haze::fuzz::sceneFile(data, size);
  return 0;
}
