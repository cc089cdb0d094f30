#include "core/memory.h"

#include <fmt/format.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <filesystem>
#include <fstream>

namespace haze {
namespace {
std::atomic<uint64_t> gLimit{0};
}  // namespace

uint64_t availableMemoryBytes() {
  std::ifstream f("/proc/meminfo");
  std::string key, unit;
  uint64_t kib = 0;
  while (f >> key >> kib >> unit)
    if (key == "MemAvailable:") return kib * 1024;
  return 0;
}

uint64_t residentBytes() {
  std::ifstream f("/proc/self/statm");
  uint64_t size = 0, resident = 0;
  if (!(f >> size >> resident)) return 0;
  return resident * uint64_t(sysconf(_SC_PAGESIZE));
}

void setMemoryLimit(uint64_t bytes) { gLimit.store(bytes); }

uint64_t memoryLimitBytes() {
  if (uint64_t set = gLimit.load()) return set;
  const uint64_t avail = availableMemoryBytes();
  if (avail == 0) return 0;
  const uint64_t margin = std::max<uint64_t>(avail / 10, 256ull << 20);
  return avail > margin ? avail - margin : avail / 2;
}

std::string memoryLimitName() {
  return gLimit.load() ? "--max-memory" : "the memory available (less a margin)";
}

std::string formatBytes(uint64_t bytes) {
  static const char* units[] = {"bytes", "KiB", "MiB", "GiB", "TiB", "PiB", "EiB"};
  double v = double(bytes);
  int u = 0;
  while (v >= 1024.0 && u < 6) v /= 1024.0, ++u;
  return u == 0 ? fmt::format("{} bytes", bytes) : fmt::format("{:.3g} {}", v, units[u]);
}

std::string memoryShortfall(uint64_t needBytes) {
  const uint64_t limit = memoryLimitBytes();
  if (limit == 0) return {};
  const uint64_t resident = residentBytes();
  const uint64_t left = limit > resident ? limit - resident : 0;
  if (needBytes <= left) return {};
  return fmt::format("about {}, more than the {} left of {}", formatBytes(needBytes),
                     formatBytes(left), memoryLimitName());
}

std::string fileMemoryShortfall(const std::string& path, uint64_t factor) {
  std::error_code ec;
  const uint64_t size = std::filesystem::file_size(path, ec);
  if (ec) return {};
  std::string shortfall = memoryShortfall(factor * size);
  if (shortfall.empty()) return {};
  return fmt::format("is {}; loading it needs {}", formatBytes(size), shortfall);
}

}  // namespace haze
