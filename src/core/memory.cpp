#include "core/memory.h"

#include <fstream>
#include <string>

namespace haze {

uint64_t availableMemoryBytes() {
  std::ifstream f("/proc/meminfo");
  std::string key, unit;
  uint64_t kib = 0;
  while (f >> key >> kib >> unit)
    if (key == "MemAvailable:") return kib * 1024;
  return 0;
}

}  // namespace haze
