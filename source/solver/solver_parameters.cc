#include <sarcomere/solver/solver_parameters.h>

namespace sarcomere
{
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
    }
    prm.leave_subsection();
  }

  void
  FiniteElementParameters::parse_parameters(ParameterHandler &prm)
  {
    prm.enter_subsection("Finite element");
    degree           = prm.get_integer("Polynomial degree");
    extra_quadrature = prm.get_integer("Extra quadrature order");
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
    prm.leave_subsection();
    AssertThrow(time_step > 0, ExcMessage("Time/Time step must be > 0."));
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
      kinsol = SUNDIALS::KINSOL<Vector<double>>::AdditionalData(
        SUNDIALS::KINSOL<Vector<double>>::AdditionalData::newton,
        /*maximum_non_linear_iterations=*/25,
        /*function_tolerance=*/1e-12,
        /*step_tolerance=*/1e-14,
        /*no_init_setup=*/false,
        /*maximum_setup_calls=*/1,
        /*maximum_newton_step=*/1e8);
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
    prm.leave_subsection();
    AssertThrow(
      kinsol.strategy ==
          SUNDIALS::KINSOL<Vector<double>>::AdditionalData::newton ||
        kinsol.strategy ==
          SUNDIALS::KINSOL<Vector<double>>::AdditionalData::linesearch,
      ExcMessage("Nonlinear solver/KINSOL/Solution strategy must be "
                 "newton or linesearch: the solver provides the "
                 "exact Jacobian."));
  }
} // namespace sarcomere
