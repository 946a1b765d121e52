// Time stepping, nonlinear and linear solver parameters.
#ifndef sarcomere_solver_solver_parameters_h
#define sarcomere_solver_solver_parameters_h

#include <deal.II/base/parameter_handler.h>
#include <deal.II/lac/vector.h>
#include <deal.II/sundials/kinsol.h>

namespace sarcomere
{
  using namespace dealii;

  struct FiniteElementParameters
  {
    unsigned int degree;           // displacement polynomial degree
    unsigned int extra_quadrature; // quadrature order above degree + 1

    static void
    declare_parameters(ParameterHandler &prm);
    void
    parse_parameters(ParameterHandler &prm);
  };

  struct TimeParameters
  {
    double       end_time;
    double       time_step;
    unsigned int max_step_cuts;    // smallest step: time_step / 2^max_step_cuts
    unsigned int max_failed_steps; // failed Newton solves in a run

    static void
    declare_parameters(ParameterHandler &prm);
    void
    parse_parameters(ParameterHandler &prm);
  };

  struct NonlinearSolverParameters
  {
    // KINSOL's own entries (AdditionalData::add_parameters), in the
    // subsection "Nonlinear solver/KINSOL". Its "Function norm stopping
    // tolerance" is the absolute tolerance on the max-norm of the residual.
    SUNDIALS::KINSOL<Vector<double>>::AdditionalData kinsol;
    double relative_tolerance; // on the max-norm, relative to the step's first

    // Binds `kinsol` to `prm`: this object must outlive the parse.
    void
    declare_parameters(ParameterHandler &prm);
    void
    parse_parameters(ParameterHandler &prm);
  };
} // namespace sarcomere

#endif
