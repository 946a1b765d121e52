// The size of the MPI job and the rank of this process, also before
// MPI_Init: the scene is read, and checked, before MPI starts.
#ifndef sarcomere_utilities_mpi_job_h
#define sarcomere_utilities_mpi_job_h

namespace sarcomere
{
  // The number of processes of the job: MPI's once it is initialised, before
  // that the launcher's (OMPI_COMM_WORLD_SIZE of Open MPI's mpirun, PMI_SIZE
  // of MPICH's Hydra), 1 without a launcher.
  unsigned int
  mpi_job_size();

  // The rank of this process in the job, likewise (OMPI_COMM_WORLD_RANK,
  // PMI_RANK), 0 without a launcher.
  unsigned int
  mpi_job_rank();
} // namespace sarcomere

#endif
