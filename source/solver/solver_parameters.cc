#include <sarcomere/solver/solver_parameters.h>
#include <sarcomere/utilities/input.h>

#include <cmath>

namespace sarcomere
{
  namespace
  {
    const NamedChoice<JacobianUpdate> jacobian_update_choice(
      {{"adaptive", JacobianUpdate::adaptive},
       {"every iteration", JacobianUpdate::every_iteration}});
    const NamedChoice<TimeScheme>
      time_scheme_choice({{"quasi-static", TimeScheme::quasi_static},
                          {"generalized-alpha", TimeScheme::generalized_alpha},
                          {"newmark", TimeScheme::newmark},
                          {"bdf2", TimeScheme::bdf2}});
    const NamedChoice<LinearSolverType>
      linear_solver_choice({{"automatic", LinearSolverType::automatic},
                            {"direct", LinearSolverType::direct},
                            {"iterative", LinearSolverType::iterative}});
    const NamedChoice<DirectSolverPackage>
      direct_package_choice({{"MUMPS", DirectSolverPackage::mumps},
                             {"KLU", DirectSolverPackage::klu},
                             {"UMFPACK", DirectSolverPackage::umfpack}});
  } // namespace

  void
  FiniteElementParameters::declare_parameters(ParameterHandler &prm)
  {
    prm.enter_subsection("Finite element");
    {
      prm.declare_entry("Polynomial degree",
                        "2",
                        Patterns::Integer(1, 2),
                        "Degree of the displacement: FE_Q on hexahedra, "
                        "FE_SimplexP on tetrahedra. With Materials/"
                        "Incompressibility = exact the pressure has degree "
                        "one less (Taylor-Hood) [-].");
      prm.declare_entry("Extra quadrature order",
                        "0",
                        Patterns::Integer(0, 3),
                        "Gauss points per direction beyond degree + 1 [-].");
      prm.declare_entry("Mapping degree",
                        "0",
                        Patterns::Integer(0, 2),
                        "Degree of the geometry of hexahedra (MappingQ): 0 "
                        "chooses the displacement's degree, and at least 2 "
                        "on the curved truncated ellipsoid; 1 gives flat "
                        "faces, as a mesh of linear cells has "
                        "(doc/elastodynamics.md, section 7). Tetrahedra are "
                        "always flat [-].");
    }
    prm.leave_subsection();
  }

  void
  FiniteElementParameters::parse_parameters(ParameterHandler &prm)
  {
    prm.enter_subsection("Finite element");
    degree           = prm.get_integer("Polynomial degree");
    extra_quadrature = prm.get_integer("Extra quadrature order");
    mapping_degree   = prm.get_integer("Mapping degree");
    prm.leave_subsection();
  }

  void
  TimeParameters::declare_parameters(ParameterHandler &prm)
  {
    prm.enter_subsection("Time");
    {
      prm.declare_entry("End time",
                        "1",
                        Patterns::Double(0, Patterns::Double::max_double_value),
                        "End of the simulation; for quasi-static load ramps a "
                        "pseudo-time [s, or the scene's time unit].");
      prm.declare_entry("Time step",
                        "0.1",
                        Patterns::Double(0, Patterns::Double::max_double_value),
                        "Step size [time unit].");
      prm.declare_entry("Maximum step cuts",
                        "4",
                        Patterns::Integer(0, 20),
                        "A step whose Newton solve fails is halved and "
                        "retried, down to Time step / 2^(this number); a "
                        "failure at that size stops the run with an error "
                        "[-].");
      prm.declare_entry("Maximum failed steps",
                        "100",
                        Patterns::Integer(0),
                        "Failed Newton solves allowed in the whole run "
                        "before it stops with an error [-].");
      prm.declare_entry(
        "Step control",
        "fixed",
        Patterns::Selection("fixed|adaptive"),
        "fixed: steps of Time step on the grid k * Time step, halved only "
        "when Newton fails; adaptive: each step sized by an estimate of its "
        "local error (the corrector against the predictor, doc/equations.md "
        "section 5b) within Error tolerance, from Time step at the start, "
        "between Minimum and Maximum time step, and ending on the valve "
        "events of the circulation.");
      prm.declare_entry("Error tolerance",
                        "1e-3",
                        Patterns::Double(1e-12, 1),
                        "With Step control = adaptive: the largest local "
                        "error of a step, relative to the largest "
                        "displacement (at least 1e-3 of the mesh's "
                        "diameter) and to the largest cavity pressure of "
                        "the run [-].");
      prm.declare_entry("Minimum time step",
                        "0",
                        Patterns::Double(0, Patterns::Double::max_double_value),
                        "With Step control = adaptive: the smallest step, "
                        "and how closely a valve event is located; 0 for "
                        "Time step / 2^(Maximum step cuts) [time unit].");
      prm.declare_entry("Maximum time step",
                        "0",
                        Patterns::Double(0, Patterns::Double::max_double_value),
                        "With Step control = adaptive: the largest step; 0 "
                        "for 20 * Time step [time unit].");
    }
    prm.leave_subsection();
  }

  void
  TimeParameters::parse_parameters(ParameterHandler &prm)
  {
    prm.enter_subsection("Time");
    end_time         = prm.get_double("End time");
    time_step        = prm.get_double("Time step");
    max_step_cuts    = prm.get_integer("Maximum step cuts");
    max_failed_steps = prm.get_integer("Maximum failed steps");
    adaptive         = prm.get("Step control") == "adaptive";
    tolerance        = prm.get_double("Error tolerance");
    min_step         = prm.get_double("Minimum time step");
    max_step         = prm.get_double("Maximum time step");
    prm.leave_subsection();
    AssertThrow(time_step > 0, ExcMessage("Time/Time step must be > 0."));
    if (min_step == 0)
      min_step = std::ldexp(time_step, -int(max_step_cuts));
    if (max_step == 0)
      max_step = 20 * time_step;
    AssertThrow(min_step <= time_step && time_step <= max_step,
                ExcMessage(
                  "Time/Minimum time step = " + Utilities::to_string(min_step) +
                  ", Time/Time step = " + Utilities::to_string(time_step) +
                  " and Time/Maximum time step = " +
                  Utilities::to_string(max_step) + " must be in this order."));
    AssertThrow(!adaptive || end_time / min_step <= 1e8,
                ExcMessage(
                  "Time/Minimum time step = " + Utilities::to_string(min_step) +
                  " allows more than 1e8 steps up to Time/End time "
                  "= " +
                  Utilities::to_string(end_time) + "."));
    // A run of more steps than this cannot end on this machine in useful
    // time, and a step below the round-off of the end time makes no
    // progress.
    AssertThrow(end_time / time_step <= 1e8,
                ExcMessage(
                  "Time/Time step = " + Utilities::to_string(time_step) +
                  " gives more than 1e8 steps up to Time/End time = " +
                  Utilities::to_string(end_time) + "."));
    AssertThrow(end_time > 0, ExcMessage("Time/End time must be > 0."));
  }

  void
  TimeIntegrationParameters::declare_parameters(ParameterHandler &prm)
  {
    prm.enter_subsection("Time integration");
    {
      prm.declare_entry(
        "Scheme",
        "quasi-static",
        Patterns::Selection(time_scheme_choice.pattern()),
        "quasi-static: no inertia, Div P = 0 at every time, rates by "
        "backward differences (u - u_n)/dt; generalized-alpha (Chung and "
        "Hulbert, second order, its high-frequency damping set by Spectral "
        "radius), newmark (Beta, Gamma) and bdf2: the balance of momentum "
        "rho u'' = Div P, which needs Materials/Density > 0 "
        "(doc/elastodynamics.md).");
      prm.declare_entry("Spectral radius",
                        "0.5",
                        Patterns::Double(0, 1),
                        "rho_inf of the generalized-alpha scheme: 1 keeps "
                        "every frequency (no numerical damping), 0 damps the "
                        "highest at once [-].");
      prm.declare_entry("Beta",
                        "0.25",
                        Patterns::Double(0, 0.5),
                        "beta of the newmark scheme; 0.25 with Gamma = 0.5 "
                        "is the average acceleration (trapezoidal) rule "
                        "[-].");
      prm.declare_entry("Gamma",
                        "0.5",
                        Patterns::Double(0.5, 1),
                        "gamma of the newmark scheme; above 0.5 it damps "
                        "and is first order [-].");
      prm.declare_entry("Initial displacement",
                        "0; 0; 0",
                        Patterns::Anything(),
                        "u(x, y, z) at t = 0, three expressions separated by "
                        "';' [length unit].");
      prm.declare_entry("Initial velocity",
                        "0; 0; 0",
                        Patterns::Anything(),
                        "v(x, y, z) at t = 0 for the dynamic schemes, three "
                        "expressions separated by ';' [length/time unit].");
    }
    prm.leave_subsection();
  }

  void
  TimeIntegrationParameters::parse_parameters(ParameterHandler &prm)
  {
    prm.enter_subsection("Time integration");
    scheme = time_scheme_choice(prm.get("Scheme"), "Time integration/Scheme");
    spectral_radius      = prm.get_double("Spectral radius");
    beta                 = prm.get_double("Beta");
    gamma                = prm.get_double("Gamma");
    initial_displacement = prm.get("Initial displacement");
    initial_velocity     = prm.get("Initial velocity");
    prm.leave_subsection();
    AssertThrow(scheme != TimeScheme::newmark || beta > 0,
                ExcMessage("Time integration/Beta must be > 0: the "
                           "schemes are implicit."));
  }

  void
  NonlinearSolverParameters::declare_parameters(ParameterHandler &prm)
  {
    prm.enter_subsection("Nonlinear solver");
    {
      prm.declare_entry("Relative tolerance",
                        "1e-10",
                        Patterns::Double(0, 0.1),
                        "Newton stops when the max-norm of the residual is "
                        "below this fraction of its value at the start of "
                        "the step (or below the absolute KINSOL/Function "
                        "norm stopping tolerance) [-].");
      // Plain Newton: with the exact Jacobian it takes 20 iterations on Land
      // Problem 1 where KINSOL's line search takes 100 (doc/equations.md,
      // section 5). deal.II 9.4's add_parameters re-sets the strategy from
      // its entry, whose default is newton, when the file is parsed.
      kinsol = SUNDIALS::KINSOL<VectorType>::AdditionalData(
        SUNDIALS::KINSOL<VectorType>::AdditionalData::newton,
        /*maximum_non_linear_iterations=*/25,
        /*function_tolerance=*/1e-12,
        /*step_tolerance=*/1e-14,
        /*no_init_setup=*/false,
        /*maximum_setup_calls=*/1,
        /*maximum_newton_step=*/1e8);
      prm.declare_entry(
        "Jacobian update",
        "adaptive",
        Patterns::Selection(jacobian_update_choice.pattern()),
        "every iteration: exact Newton, the Jacobian and its factorisation "
        "or preconditioner rebuilt at every iterate (quadratic "
        "convergence); adaptive: kept across iterations and time steps "
        "and rebuilt when an iteration reduces the residual by less than "
        "Slow convergence ratio, or when a solve with it fails (then the "
        "step is retried with exact Newton).");
      prm.declare_entry("Predictor",
                        "previous",
                        Patterns::Selection("previous|extrapolation"),
                        "The start of Newton's method at each step: the "
                        "previous solution, or its linear extrapolation in "
                        "time u_n + dt_n+1 / dt_n (u_n - u_n-1) (and the "
                        "cavity pressure likewise), which saves iterations "
                        "on smooth runs such as a heartbeat; with Newmark "
                        "and generalized-alpha the extrapolation is u_n + "
                        "dt v_n + dt^2/2 a_n, which keeps the acceleration.");
      prm.declare_entry("Slow convergence ratio",
                        "0.3",
                        Patterns::Double(0, 1),
                        "With adaptive Jacobian updates: rebuild the "
                        "Jacobian when |R_k+1| > ratio |R_k| (max-norms) "
                        "[-].");
      prm.enter_subsection("KINSOL");
      kinsol.add_parameters(prm);
      prm.leave_subsection();
    }
    prm.leave_subsection();
  }

  void
  NonlinearSolverParameters::parse_parameters(ParameterHandler &prm)
  {
    prm.enter_subsection("Nonlinear solver");
    relative_tolerance = prm.get_double("Relative tolerance");
    jacobian_update =
      jacobian_update_choice(prm.get("Jacobian update"),
                             "Nonlinear solver/Jacobian update");
    slow_convergence_ratio = prm.get_double("Slow convergence ratio");
    extrapolate            = prm.get("Predictor") == "extrapolation";
    prm.leave_subsection();
    AssertThrow(kinsol.strategy ==
                    SUNDIALS::KINSOL<VectorType>::AdditionalData::newton ||
                  kinsol.strategy ==
                    SUNDIALS::KINSOL<VectorType>::AdditionalData::linesearch,
                ExcMessage("Nonlinear solver/KINSOL/Solution strategy must be "
                           "newton or linesearch: the solver provides the "
                           "exact Jacobian."));
    // KINSOL takes 0 for its default (200), not for no iteration at all.
    AssertThrow(kinsol.maximum_non_linear_iterations > 0,
                ExcMessage("Nonlinear solver/KINSOL/Maximum number of "
                           "nonlinear iterations = 0: a step needs at least "
                           "one Newton iteration (KINSOL would silently take "
                           "its default of 200); set 1 or more."));
  }

  void
  LinearSolverParameters::declare_parameters(ParameterHandler &prm)
  {
    prm.enter_subsection("Linear solver");
    {
      prm.declare_entry(
        "Type",
        "automatic",
        Patterns::Selection(linear_solver_choice.pattern()),
        "direct: a sparse LU factorisation (Direct solver); iterative: "
        "FGMRES with a block-triangular preconditioner, one algebraic "
        "multigrid V-cycle (ML) on the displacement block and the pressure "
        "mass matrix scaled by the tangent shear stiffness for the Schur "
        "complement, or AMG alone without a pressure; automatic: direct up "
        "to Direct solver DoF limit DoFs, iterative above.");
      prm.declare_entry("Direct solver",
                        "MUMPS",
                        Patterns::Selection(direct_package_choice.pattern()),
                        "MUMPS (Amesos, on all ranks, symbolic factorisation "
                        "kept while the sparsity is unchanged), KLU (Amesos, "
                        "serial on rank 0) or UMFPACK (one rank only).");
      prm.declare_entry("Direct solver DoF limit",
                        "100000",
                        Patterns::Integer(0),
                        "With Type = automatic: the largest problem solved "
                        "with the direct solver [DoFs].");
      prm.declare_entry("Relative tolerance",
                        "1e-3",
                        Patterns::Double(0, 1),
                        "FGMRES stops when the 2-norm of the linear residual "
                        "is below this fraction of the right-hand side's. "
                        "With kept Jacobians Newton converges linearly "
                        "anyway, at the same rate down to about 1e-3 "
                        "(doc/solvers.md); with Nonlinear solver/Jacobian "
                        "update = every iteration, 1e-8 keeps quadratic "
                        "convergence [-].");
      prm.declare_entry("Maximum iterations",
                        "500",
                        Patterns::Integer(1),
                        "FGMRES iterations per linear solve; more is a "
                        "failed Newton iteration [-].");
      prm.declare_entry("Inexact Newton",
                        "false",
                        Patterns::Bool(),
                        "Stop FGMRES at KINSOL's forcing-term tolerance "
                        "when that is looser than Relative tolerance.");
      prm.declare_entry("AMG smoother sweeps",
                        "2",
                        Patterns::Integer(1, 10),
                        "Chebyshev smoother sweeps per level of the ML "
                        "V-cycle [-].");
      prm.declare_entry("AMG aggregation threshold",
                        "0.02",
                        Patterns::Double(0, 1),
                        "ML's drop tolerance when building the aggregates "
                        "[-].");
    }
    prm.leave_subsection();
  }

  void
  LinearSolverParameters::parse_parameters(ParameterHandler &prm)
  {
    prm.enter_subsection("Linear solver");
    type = linear_solver_choice(prm.get("Type"), "Linear solver/Type");
    direct_package            = direct_package_choice(prm.get("Direct solver"),
                                           "Linear solver/Direct solver");
    direct_dof_limit          = prm.get_integer("Direct solver DoF limit");
    relative_tolerance        = prm.get_double("Relative tolerance");
    max_iterations            = prm.get_integer("Maximum iterations");
    inexact_newton            = prm.get_bool("Inexact Newton");
    amg_smoother_sweeps       = prm.get_integer("AMG smoother sweeps");
    amg_aggregation_threshold = prm.get_double("AMG aggregation threshold");
    prm.leave_subsection();
  }
} // namespace sarcomere
