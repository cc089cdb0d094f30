// haze: volumetric photon density estimation. `haze render`, `haze info`, `haze diff`,
// `haze smoke`, `haze convert` (app/commands/cli.cpp).
#include "app/commands/cli.h"

int main(int argc, char** argv) {
  haze::CommandLine cli;
  if (auto status = cli.parse(argc, argv)) return *status;
  return cli.run();
}
