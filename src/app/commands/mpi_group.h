// MPI for haze render (built when OpenMPI is installed; HAZE_MPI): when haze runs under
// mpirun or srun, every rank renders its share of the passes (PassGroup) and rank 0
// writes the image, the checkpoints and the summary. A rank that fails ends the whole
// job with a non-zero status.
#pragma once
#include "integrators/render.h"

namespace haze {

// Starts MPI if this process was launched by an MPI launcher (and haze was built with
// MPI); a no-op otherwise. Call once, first thing in main.
void startMpi(int& argc, char**& argv);
// Ends MPI normally (status 0), or aborts every rank (status != 0 with more than one
// rank, so that no rank waits forever for one that failed). Returns the status.
int finishMpi(int status);
// The ranks of this job, or null when there is one process.
PassGroup* mpiGroup();
// This process's rank (0 without MPI).
int mpiRank();

}  // namespace haze
