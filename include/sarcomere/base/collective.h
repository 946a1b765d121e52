// Errors under MPI: what fails on one rank fails on every rank, with the
// message of the rank that failed (a rank that throws alone would leave the
// others waiting in a collective call).
#ifndef sarcomere_base_collective_h
#define sarcomere_base_collective_h

#include <deal.II/base/exceptions.h>

#include <deal.II/base/mpi.h>

#include <sarcomere/utilities/input.h>

#include <string>

namespace sarcomere
{
  // Runs `f` on every rank; if it throws on any, throws on all, with its
  // message where it failed and `elsewhere` on the other ranks.
  template <typename Function>
  void
  collectively(const MPI_Comm     comm,
               const Function    &f,
               const std::string &elsewhere)
  {
    std::string problem;
    try
      {
        f();
      }
    catch (const std::exception &exc)
      {
        problem = error_message(exc);
      }
    AssertThrow(!dealii::Utilities::MPI::logical_or(!problem.empty(), comm),
                dealii::ExcMessage(problem.empty() ? elsewhere : problem));
  }
} // namespace sarcomere

#endif
