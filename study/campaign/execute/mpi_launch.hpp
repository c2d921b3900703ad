#pragma once
// Whether this process was started by an MPI launcher, read from the environment the launchers
// set, so that a build without MPI (or a run without mpirun) never initialises MPI.

namespace dmls::campaign {

/// The number of ranks the launcher started (OMPI_COMM_WORLD_SIZE for OpenMPI's mpirun,
/// PMI_SIZE for MPICH's Hydra and srun with PMI-2); 1 when no launcher started this process.
int mpi_launch_size();

}  // namespace dmls::campaign
