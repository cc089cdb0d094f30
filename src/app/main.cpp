// haze: volumetric photon density estimation. `haze render`, `haze info`, `haze diff`,
// `haze merge`, `haze smoke`, `haze convert` (app/commands/cli.cpp). Under mpirun, the
// ranks share a render's passes (app/commands/mpi_group.h).
#include "app/commands/cli.h"
#include "app/commands/mpi_group.h"

int main(int argc, char** argv) {
  haze::startMpi(argc, argv);
  haze::CommandLine cli;
  if (auto status = cli.parse(argc, argv)) return haze::finishMpi(*status);
  return haze::finishMpi(cli.run());
}
