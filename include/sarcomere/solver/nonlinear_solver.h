// One time step's nonlinear problem R(u; t_{n+1}) = 0 (doc/equations.md,
// section 5): a linearised predictor for changed Dirichlet values, then
// SUNDIALS KINSOL with the exact Jacobian and a sparse direct solver.
#ifndef sarcomere_solver_nonlinear_solver_h
#define sarcomere_solver_nonlinear_solver_h

#include <deal.II/base/timer.h>
#include <deal.II/lac/sparse_direct.h>
#include <deal.II/lac/sparse_matrix.h>
#include <deal.II/lac/vector.h>

#include <sarcomere/solver/assembler.h>
#include <sarcomere/solver/discretisation.h>

#include <limits>
#include <vector>

namespace sarcomere
{
  // What one Newton solve did.
  struct NewtonReport
  {
    bool         converged  = false;
    unsigned int iterations = 0;
    std::vector<double>
      residuals; // max-norm at each Jacobian set-up, then final
  };

  class NonlinearSolver
  {
  public:
    NonlinearSolver(const Scene          &scene,
                    const Discretisation &discretisation,
                    Assembler            &assembler,
                    TimerOutput          &timer);

    // Sizes the Jacobian on the sparsity pattern of the discretisation and
    // measures the force scale in the reference configuration (the
    // quadrature-point history must be set up).
    void
    setup();

    // The residual max-norm below which a residual is round-off: 1e3
    // machine epsilons of the force scale of the problem.
    double
    round_off_floor() const
    {
      return 1e3 * std::numeric_limits<double>::epsilon() * force_scale;
    }

    // Solves R(u; t_new) = 0 starting from u, the accepted solution at the
    // previous time (the assembler's step must be set). On success u is the
    // solution; otherwise u is left as it was.
    NewtonReport
    solve(Vector<double> &u, const double t_new);

    SparseMatrix<double> &
    jacobian()
    {
      return matrix;
    }

  private:
    // u += one linearised step towards the Dirichlet values at t_new.
    void
    predict(Vector<double> &u, const double t_new);

    const Scene          &scene;
    const Discretisation &discretisation;
    Assembler            &assembler;
    TimerOutput          &timer;
    SparseMatrix<double>  matrix;
    SparseDirectUMFPACK   factorization;
    double                force_scale = 0;
  };
} // namespace sarcomere

#endif
