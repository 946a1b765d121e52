#include <deal.II/base/mpi.h>

#include <sarcomere/utilities/mpi_job.h>

#include <algorithm>
#include <cstdlib>
#include <initializer_list>

namespace sarcomere
{
  namespace
  {
    // The first of the environment variables `names` that holds a
    // non-negative integer, or `fallback`.
    unsigned int
    from_environment(const std::initializer_list<const char *> names,
                     const unsigned int                        fallback)
    {
      for (const char *name : names)
        if (const char *value = std::getenv(name))
          {
            char      *end    = nullptr;
            const long number = std::strtol(value, &end, 10);
            if (end != value && *end == '\0' && number >= 0)
              return static_cast<unsigned int>(number);
          }
      return fallback;
    }
  } // namespace

  unsigned int
  mpi_job_size()
  {
    if (dealii::Utilities::MPI::job_supports_mpi())
      return dealii::Utilities::MPI::n_mpi_processes(MPI_COMM_WORLD);
    return std::max(1u,
                    from_environment({"OMPI_COMM_WORLD_SIZE", "PMI_SIZE"}, 1));
  }

  unsigned int
  mpi_job_rank()
  {
    if (dealii::Utilities::MPI::job_supports_mpi())
      return dealii::Utilities::MPI::this_mpi_process(MPI_COMM_WORLD);
    return from_environment({"OMPI_COMM_WORLD_RANK", "PMI_RANK"}, 0);
  }
} // namespace sarcomere
