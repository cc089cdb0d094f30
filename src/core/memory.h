// What the machine has: the memory available to a new allocation now (MemAvailable).
#pragma once
#include <cstdint>

namespace haze {

// MemAvailable from /proc/meminfo, in bytes; 0 if unknown.
uint64_t availableMemoryBytes();

}  // namespace haze
