// Time stepping, nonlinear and linear solver parameters.
#ifndef sarcomere_solver_solver_parameters_h
#define sarcomere_solver_solver_parameters_h

#include <deal.II/base/parameter_handler.h>
#include <deal.II/lac/vector.h>
#include <deal.II/sundials/kinsol.h>

#include <sarcomere/solver/linear_algebra.h>

namespace sarcomere
{
  using namespace dealii;

  struct FiniteElementParameters
  {
    unsigned int degree;           // displacement polynomial degree
    unsigned int extra_quadrature; // quadrature order above degree + 1
    unsigned int mapping_degree;   // of hexahedra; 0: automatic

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
    // Time/Step control = adaptive (doc/equations.md, section 5b): steps
    // chosen by an estimate of the local error, between min_step and
    // max_step, with valve events located inside a step.
    bool   adaptive;
    double tolerance; // of the relative local error of a step
    double min_step, max_step;

    static void
    declare_parameters(ParameterHandler &prm);
    void
    parse_parameters(ParameterHandler &prm);
  };

  // The time discretisation of the balance of momentum (doc/elastodynamics.md):
  // quasi-static (no inertia, rates by backward differences), or rho u''
  // with one of three implicit schemes.
  enum class TimeScheme
  {
    quasi_static,
    generalized_alpha, // Chung and Hulbert, with the spectral radius rho_inf
    newmark,           // beta, gamma
    bdf2               // backward differences of order two
  };

  struct TimeIntegrationParameters
  {
    TimeScheme  scheme;
    double      spectral_radius;      // rho_inf of the generalised-alpha scheme
    double      beta, gamma;          // of the Newmark scheme
    std::string initial_displacement; // u(x, 0), three expressions of x, y, z
    std::string initial_velocity;     // v(x, 0), likewise

    // Whether the scheme has inertia.
    bool
    dynamic() const
    {
      return scheme != TimeScheme::quasi_static;
    }

    static void
    declare_parameters(ParameterHandler &prm);
    void
    parse_parameters(ParameterHandler &prm);
  };

  // How often the Jacobian (and its factorisation or preconditioner) is
  // rebuilt (doc/solvers.md, section 3).
  enum class JacobianUpdate
  {
    every_iteration, // exact Newton: quadratic convergence
    adaptive         // kept across iterations and steps while it converges
  };

  struct NonlinearSolverParameters
  {
    JacobianUpdate jacobian_update;
    // With adaptive updates: rebuild when an iteration reduced the residual
    // max-norm by less than this factor.
    double slow_convergence_ratio;
    // KINSOL's own entries (AdditionalData::add_parameters), in the
    // subsection "Nonlinear solver/KINSOL". Its "Function norm stopping
    // tolerance" is the absolute tolerance on the max-norm of the residual.
    SUNDIALS::KINSOL<VectorType>::AdditionalData kinsol;
    double relative_tolerance; // on the max-norm, relative to the step's first
    // Start each step from the linear extrapolation of the last two accepted
    // states instead of the last one.
    bool extrapolate;

    // Binds `kinsol` to `prm`: this object must outlive the parse.
    void
    declare_parameters(ParameterHandler &prm);
    void
    parse_parameters(ParameterHandler &prm);
  };
  enum class LinearSolverType
  {
    automatic, // direct up to `direct_dof_limit` DoFs, iterative above
    direct,
    iterative
  };

  enum class DirectSolverPackage
  {
    mumps,  // Amesos_Mumps: parallel, symbolic factorisation reused
    klu,    // Amesos_Klu: serial factorisation on rank 0
    umfpack // deal.II's SparseDirectUMFPACK: one rank only
  };

  struct LinearSolverParameters
  {
    LinearSolverType        type;
    DirectSolverPackage     direct_package;
    types::global_dof_index direct_dof_limit;
    double                  relative_tolerance; // FGMRES, on the 2-norm
    unsigned int            max_iterations;
    bool                    inexact_newton; // take KINSOL's forcing term
    unsigned int            amg_smoother_sweeps;
    double                  amg_aggregation_threshold;

    static void
    declare_parameters(ParameterHandler &prm);
    void
    parse_parameters(ParameterHandler &prm);
  };
} // namespace sarcomere

#endif
