#include <deal.II/sundials/kinsol.h>

#include <sarcomere/solver/nonlinear_solver.h>

#include <cmath>
#include <limits>

namespace sarcomere
{
  NonlinearSolver::NonlinearSolver(const Scene          &scene,
                                   const Discretisation &discretisation,
                                   Assembler            &assembler,
                                   TimerOutput          &timer)
    : scene(scene)
    , discretisation(discretisation)
    , assembler(assembler)
    , timer(timer)
  {}

  // The force scale of the problem: the largest diagonal entry of the
  // Jacobian in the reference configuration (a stiffness times a length)
  // times the largest cell diameter, i.e. about the nodal force of a unit
  // strain of the stiffest cell. It is fixed for the run: residuals below
  // 1e3 machine epsilons of it are round-off in any state, whereas a scale
  // taken from the current state (e.g. a decaying active stress) falls
  // below the round-off floor of the residual late in a twitch.
  void
  NonlinearSolver::setup()
  {
    matrix.reinit(discretisation.sparsity_pattern);
    assembler.assemble(Vector<double>(discretisation.dof_handler.n_dofs()),
                       nullptr,
                       &matrix,
                       discretisation.zero_constraints);
    double stiffness = 0;
    for (unsigned int i = 0; i < matrix.m(); ++i)
      if (!discretisation.zero_constraints.is_constrained(i))
        stiffness = std::max(stiffness, std::abs(matrix.diag_element(i)));
    double diameter = 0;
    for (const auto &cell :
         discretisation.triangulation.active_cell_iterators())
      diameter = std::max(diameter, cell->diameter());
    force_scale = stiffness * diameter;
    AssertThrow(std::isfinite(force_scale) && force_scale > 0,
                ExcMessage(
                  "The Jacobian in the reference configuration has no "
                  "positive diagonal: check the material parameters."));
  }

  // Predictor for a change of the Dirichlet values g (eq. 4.3): one
  // linearised step K_ff du_f = -R_f - K_fc du_c, du_c = g(t) - u_c, which
  // spreads the boundary increment into the interior (setting only the
  // boundary values could invert the boundary cells).
  void
  NonlinearSolver::predict(Vector<double> &u, const double t_new)
  {
    AffineConstraints<double> increment =
      discretisation.dirichlet_constraints(t_new);
    double change = 0;
    for (const auto &line : increment.get_lines())
      {
        // Store -du_c: the copier forms R_f - K_fc (-du_c).
        const double du_c = line.inhomogeneity - u(line.index);
        increment.set_inhomogeneity(line.index, -du_c);
        change = std::max(change, std::abs(du_c));
      }
    if (change == 0)
      return;
    Vector<double> residual;
    assembler.assemble(u, &residual, &matrix, increment);
    Vector<double> minus_du(u.size());
    factorization.factorize(matrix);
    factorization.vmult(minus_du, residual);
    increment.distribute(minus_du);
    u -= minus_du;
  }

  NewtonReport
  NonlinearSolver::solve(Vector<double> &u, const double t_new)
  {
    const AffineConstraints<double> &zero = discretisation.zero_constraints;
    NewtonReport                     report;
    const Vector<double>             start = u;
    Vector<double>                   residual;
    try
      {
        predict(u, t_new);
        assembler.assemble(u, &residual, nullptr, zero);
      }
    catch (const std::exception &)
      {
        u = start;
        report.residuals.push_back(std::numeric_limits<double>::quiet_NaN());
        return report;
      }
    const double initial_residual = residual.linfty_norm();
    // Below 1e3 machine epsilons of the force scale a residual is round-off.
    const double tolerance =
      std::max({scene.nonlinear_solver.kinsol.function_tolerance,
                scene.nonlinear_solver.relative_tolerance * initial_residual,
                round_off_floor()});
    report.residuals.push_back(initial_residual);
    if (initial_residual <= tolerance)
      {
        report.converged = true;
        return report;
      }
    if (!std::isfinite(initial_residual))
      {
        u = start;
        return report;
      }
    report.residuals.clear();

    auto data               = scene.nonlinear_solver.kinsol;
    data.function_tolerance = tolerance;
    SUNDIALS::KINSOL<Vector<double>> kinsol(data);
    kinsol.reinit_vector = [&](Vector<double> &v) {
      v.reinit(discretisation.dof_handler.n_dofs());
    };
    kinsol.residual = [&](const Vector<double> &x, Vector<double> &F) {
      try
        {
          assembler.assemble(x, &F, nullptr, zero);
        }
      catch (const std::exception &)
        {
          return 1; // recoverable: e.g. an inverted element in a trial state
        }
      return 0;
    };
    // The 9.4 wrapper ignores the return value of setup_jacobian: a failed
    // set-up is remembered and reported by the linear solve instead.
    bool jacobian_failed  = false;
    kinsol.setup_jacobian = [&](const Vector<double> &x,
                                const Vector<double> &F) {
      report.residuals.push_back(F.linfty_norm());
      try
        {
          assembler.assemble(x, nullptr, &matrix, zero);
          TimerOutput::Scope timer_section(timer, "Factorise (UMFPACK)");
          factorization.factorize(matrix);
          jacobian_failed = false;
        }
      catch (const std::exception &)
        {
          jacobian_failed = true;
        }
      return 0;
    };
    kinsol.solve_with_jacobian =
      [&](const Vector<double> &rhs, Vector<double> &dst, const double) {
        if (jacobian_failed)
          {
            dst = 0;
            return 1;
          }
        TimerOutput::Scope timer_section(timer, "Solve (UMFPACK)");
        factorization.vmult(dst, rhs);
        return 0;
      };

    try
      {
        report.iterations = kinsol.solve(u);
        // Release builds of KINSOL do not report failure: check it here.
        assembler.assemble(u, &residual, nullptr, zero);
        const double final_residual = residual.linfty_norm();
        report.residuals.push_back(final_residual);
        report.converged =
          std::isfinite(final_residual) && final_residual <= tolerance;
      }
    catch (const std::exception &)
      {
        report.converged = false;
      }
    if (!report.converged)
      u = start;
    return report;
  }
} // namespace sarcomere
