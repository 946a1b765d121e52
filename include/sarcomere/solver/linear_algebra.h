// The linear algebra of the solver: Trilinos (Epetra) MPI block vectors and
// block sparse matrices, one block for the displacement and, with the
// mixed formulation, one for the pressure (doc/solvers.md).
#ifndef sarcomere_solver_linear_algebra_h
#define sarcomere_solver_linear_algebra_h

#include <deal.II/lac/trilinos_block_sparse_matrix.h>
#include <deal.II/lac/trilinos_parallel_block_vector.h>
#include <deal.II/lac/trilinos_sparse_matrix.h>
#include <deal.II/lac/trilinos_vector.h>

#include <cmath>

namespace sarcomere
{
  using namespace dealii;

  // Owned entries only (what KINSOL and the linear solvers see), or owned
  // plus ghost entries (for evaluation on the locally owned cells).
  using VectorType = TrilinosWrappers::MPI::BlockVector;
  using MatrixType = TrilinosWrappers::BlockSparseMatrix;

  // Whether every entry of v is finite: the max-norm skips NaN, the 2-norm
  // does not.
  inline bool
  is_finite(const VectorType &v)
  {
    return std::isfinite(v.l2_norm());
  }
} // namespace sarcomere

#endif
