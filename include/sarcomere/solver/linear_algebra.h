// The linear algebra of the solver: Trilinos (Epetra) MPI block vectors and
// block sparse matrices, one block for the displacement and, with the
// mixed formulation, one for the pressure (doc/solvers.md).
#ifndef sarcomere_solver_linear_algebra_h
#define sarcomere_solver_linear_algebra_h

#include <deal.II/lac/trilinos_block_sparse_matrix.h>
#include <deal.II/lac/trilinos_parallel_block_vector.h>
#include <deal.II/lac/trilinos_sparse_matrix.h>
#include <deal.II/lac/trilinos_vector.h>

#include <algorithm>
#include <cmath>
#include <vector>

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

  // The locally owned entries of v, block after block (for a checkpoint),
  // and back into a vector of the same layout.
  inline std::vector<double>
  owned_values(const VectorType &v)
  {
    std::vector<double> values;
    for (unsigned int b = 0; b < v.n_blocks(); ++b)
      values.insert(values.end(), v.block(b).begin(), v.block(b).end());
    return values;
  }

  inline void
  set_owned_values(const std::vector<double> &values, VectorType &v)
  {
    AssertDimension(values.size(), v.locally_owned_size());
    auto from = values.begin();
    for (unsigned int b = 0; b < v.n_blocks(); ++b)
      {
        std::copy(from,
                  from + v.block(b).locally_owned_size(),
                  v.block(b).begin());
        from += v.block(b).locally_owned_size();
      }
  }
} // namespace sarcomere

#endif
