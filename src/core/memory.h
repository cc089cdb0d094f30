// What the machine has, and what haze may use of it: the memory budget that renders
// (photon maps, film) and scene loading (meshes, volume grids) are checked against
// before they allocate. The budget is process-wide, set once by the command line
// (--max-memory); the default is the available memory less a margin.
#pragma once
#include <cstdint>
#include <string>

namespace haze {

// MemAvailable from /proc/meminfo, in bytes; 0 if unknown.
uint64_t availableMemoryBytes();

// Resident memory of this process now, in bytes; 0 if unknown.
uint64_t residentBytes();

// Sets the budget in bytes (--max-memory); 0 restores the default.
void setMemoryLimit(uint64_t bytes);

// The budget in bytes: the one set, else MemAvailable less max(10 %, 256 MiB); 0 if
// neither is known (then nothing is refused).
uint64_t memoryLimitBytes();

// How messages name the budget: "--max-memory" or "the memory available (less a margin)".
std::string memoryLimitName();

// A size for messages, three significant digits: "312 KiB", "4.5 MiB", "1 TiB".
std::string formatBytes(uint64_t bytes);

// Empty if `needBytes` more fit beside what is resident now; otherwise a phrase for an
// error message: "about 4.5 GiB, more than the 1.2 GiB left of --max-memory".
std::string memoryShortfall(uint64_t needBytes);

// The same for a file that takes `factor` times its size to load: empty if it fits (or
// its size is unknown), else "is 1 GiB; loading it needs about 4 GiB, more than ...".
std::string fileMemoryShortfall(const std::string& path, uint64_t factor);

}  // namespace haze
