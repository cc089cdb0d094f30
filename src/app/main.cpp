// haze: volumetric photon density estimation. `haze render`, `haze info`, `haze diff`,
// `haze merge`, `haze smoke`, `haze convert` (app/commands/cli.cpp). Under mpirun, the
// ranks share a render's passes (app/commands/mpi_group.h).
#include "app/commands/cli.h"
#include "app/commands/mpi_group.h"

#if defined(__GLIBC__)
#include <malloc.h>
#endif

namespace {
// glibc hands large blocks back to the system as soon as they are freed (mmap above a
// threshold, and trimming the heap's top), so every pass's photon batches and maps
// fault their pages in anew, and the page faults of two threads contend. With these
// settings photon tracing scales 1.81 to 1.83 times on 2 threads instead of 1.76
// (docs/results.md, stop 32). 32 MiB is the largest mmap threshold mallopt takes on
// 64-bit; larger blocks still come from mmap.
void keepFreedMemory() {
#if defined(__GLIBC__)
  mallopt(M_MMAP_THRESHOLD, 32 << 20);
  mallopt(M_TRIM_THRESHOLD, 1 << 30);
#endif
}
}  // namespace

int main(int argc, char** argv) {
  keepFreedMemory();
  haze::startMpi(argc, argv);
  haze::CommandLine cli;
  if (auto status = cli.parse(argc, argv)) return haze::finishMpi(*status);
  return haze::finishMpi(cli.run());
}
