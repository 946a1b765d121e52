#include <deal.II/base/mpi.h>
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
    , linear_solver(scene.linear_solver, discretisation, timer)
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
    const Discretisation &d = discretisation;
    matrix.reinit(d.sparsity_pattern);
    linear_solver.setup();
    if (linear_solver.needs_pressure_mass())
      pressure_mass.reinit(d.sparsity_pattern.block(1, 1));
    VectorType zero;
    d.reinit_owned(zero);
    assembler.assemble(zero, nullptr, &matrix, d.zero_constraints);
    double                  stiffness = 0;
    types::global_dof_index offset    = 0;
    for (unsigned int b = 0; b < d.dofs_per_block.size(); ++b)
      {
        for (const auto i : d.owned_partitioning[b])
          if (!d.zero_constraints.is_constrained(offset + i))
            stiffness =
              std::max(stiffness, std::abs(matrix.block(b, b).diag_element(i)));
        offset += d.dofs_per_block[b];
      }
    double diameter = 0;
    for (const auto &cell : d.owned_cells())
      diameter = std::max(diameter, cell->diameter());
    force_scale = Utilities::MPI::max(stiffness, d.mpi_communicator) *
                  Utilities::MPI::max(diameter, d.mpi_communicator);
    AssertThrow(std::isfinite(force_scale) && force_scale > 0,
                ExcMessage(
                  "The Jacobian in the reference configuration has no "
                  "positive diagonal: check the material parameters."));
  }

  void
  NonlinearSolver::update_jacobian(const VectorType &x, NewtonReport &report)
  {
    linear_solver.invalidate();
    assembler.assemble(x,
                       nullptr,
                       &matrix,
                       discretisation.zero_constraints,
                       linear_solver.needs_pressure_mass() ? &pressure_mass :
                                                             nullptr);
    linear_solver.factorize(matrix, pressure_mass);
    ++report.jacobian_updates;
  }

  // Predictor for a change of the Dirichlet values g (eq. 4.3): one
  // linearised step K_ff du_f = -R_f - K_fc du_c, du_c = g(t) - u_c, which
  // spreads the boundary increment into the interior (setting only the
  // boundary values could invert the boundary cells). K_fc comes from the
  // cell tangents at u; K_ff may be the kept Jacobian.
  void
  NonlinearSolver::predict(VectorType &u, const double t_new)
  {
    AffineConstraints<double> increment =
      discretisation.dirichlet_constraints(t_new);
    VectorType ghosted;
    discretisation.reinit_ghosted(ghosted);
    ghosted       = u;
    double change = 0;
    for (const auto &line : increment.get_lines())
      {
        // Store -du_c: the copier forms R_f - K_fc (-du_c).
        const double du_c = line.inhomogeneity - ghosted(line.index);
        increment.set_inhomogeneity(line.index, -du_c);
        change = std::max(change, std::abs(du_c));
      }
    if (Utilities::MPI::max(change, discretisation.mpi_communicator) == 0)
      return;
    NewtonReport unused;
    if (!linear_solver.ready())
      update_jacobian(u, unused);
    VectorType residual;
    assembler.assemble(u, &residual, nullptr, increment, nullptr, true);
    // The constrained rows of the kept K are identity rows: their residual
    // entries are zero, and the constrained increments are set below.
    VectorType minus_du;
    discretisation.reinit_owned(minus_du);
    linear_solver.solve(residual, minus_du, 0.);
    increment.distribute(minus_du);
    u -= minus_du;
  }

  bool
  NonlinearSolver::kinsol_solve(VectorType   &u,
                                const double  tolerance,
                                const bool    adaptive,
                                NewtonReport &report,
                                VectorType   &residual)
  {
    const AffineConstraints<double> &zero = discretisation.zero_constraints;
    auto                             data = scene.nonlinear_solver.kinsol;
    data.function_tolerance               = tolerance;
    // KINSOL sets up the Jacobian every iteration (exact Newton), or only
    // when we ask for it below (adaptive: never by itself).
    data.maximum_setup_calls =
      adaptive ? data.maximum_non_linear_iterations + 1 : 1;
    data.no_init_setup = adaptive && linear_solver.ready();
    SUNDIALS::KINSOL<VectorType> kinsol(data, discretisation.mpi_communicator);

    const double ratio     = scene.nonlinear_solver.slow_convergence_ratio;
    double       last_norm = -1;
    bool         slow      = false; // the last iteration reduced |R| too little
    bool         fresh     = false; // the Jacobian was built at the iterate
    VectorType   last_x;            // the newest iterate
    kinsol.reinit_vector = [&](VectorType &v) {
      discretisation.reinit_owned(v);
    };
    // After each linear solve KINSOL asks for F(x + sigma p), with sigma |p|
    // about sqrt(eps) |x|, to form J p by a difference quotient (for its
    // forcing term) before it evaluates the full step (sigma = 1). With the
    // Jacobian at hand, F(x) + sigma J p is that value to O(sigma^2 |p|^2)
    // for the price of one product instead of one more assembly.
    VectorType last_F, step; // at last_x; the last Newton step
    bool       step_pending        = false;
    const auto difference_quotient = [&](const VectorType &x, VectorType &F) {
      if (!step_pending || !linear_solver.ready())
        return false;
      step_pending = false;
      VectorType d = x;
      d -= last_x;
      const double sigma = (d * step) / (step * step);
      if (!std::isfinite(sigma) || std::abs(sigma - 1.) < 1e-10)
        return false;
      d.add(-sigma, step);
      if (d.linfty_norm() > 1e-6 * std::abs(sigma) * step.linfty_norm())
        return false;
      matrix.vmult(F, step);
      F.sadd(sigma, 1., last_F);
      return true;
    };
    // KINSOL's first evaluation is at the start, whose residual is known.
    const VectorType start = u;
    bool             first = true;
    kinsol.residual        = [&](const VectorType &x, VectorType &F) {
      if (difference_quotient(x, F))
        return 0;
      if (first)
        {
          first        = false;
          VectorType d = x;
          d -= start;
          if (d.linfty_norm() == 0)
            {
              F         = residual;
              last_norm = F.linfty_norm();
              last_x    = x;
              last_F    = F;
              return 0;
            }
        }
      try
        {
          assembler.assemble(x, &F, nullptr, zero);
        }
      catch (const std::exception &)
        {
          slow = true;
          return 1; // recoverable: e.g. an inverted element in a trial state
        }
      const double norm = F.linfty_norm();
      if (last_norm >= 0) // the first evaluation is at the start: known
        report.residuals.push_back(norm);
      slow      = last_norm >= 0 && norm > ratio * last_norm;
      last_norm = norm;
      last_x    = x;
      last_F    = F;
      return 0;
    };
    // The 9.4 wrapper ignores the return value of setup_jacobian: a failed
    // set-up is remembered and reported by the linear solve instead.
    bool jacobian_failed  = false;
    kinsol.setup_jacobian = [&](const VectorType &x, const VectorType &) {
      try
        {
          update_jacobian(x, report);
          jacobian_failed = false;
          fresh           = true;
        }
      catch (const std::exception &)
        {
          jacobian_failed = true;
        }
      return 0;
    };
    kinsol.solve_with_jacobian =
      [&](const VectorType &rhs, VectorType &dst, const double tol) {
        try
          {
            if (adaptive && (!linear_solver.ready() || (slow && !fresh)))
              {
                update_jacobian(last_x, report);
                jacobian_failed = false;
              }
            if (jacobian_failed)
              return 1;
            fresh = false;
            report.linear_iterations += linear_solver.solve(rhs, dst, tol);
            step         = dst;
            step_pending = true;
          }
        catch (const std::exception &)
          {
            linear_solver.invalidate();
            return 1;
          }
        return 0;
      };

    try
      {
        report.iterations += kinsol.solve(u);
      }
    catch (const std::exception &)
      {}
    // The residual at the returned iterate, if KINSOL evaluated it last.
    if (last_x.size() != u.size())
      return false;
    VectorType d = u;
    d -= last_x;
    if (d.linfty_norm() != 0)
      return false;
    residual = last_F;
    return true;
  }

  NewtonReport
  NonlinearSolver::solve(VectorType &u, const double t_new)
  {
    const AffineConstraints<double> &zero = discretisation.zero_constraints;
    NewtonReport                     report;
    const VectorType                 start = u;
    VectorType                       residual;
    try
      {
        predict(u, t_new);
        assembler.assemble(u, &residual, nullptr, zero);
      }
    catch (const std::exception &)
      {
        u = start;
        linear_solver.invalidate();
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

    // Adaptive updates first; if KINSOL fails with them, exact Newton from
    // the predicted state.
    const VectorType predicted          = u;
    const VectorType predicted_residual = residual;
    const bool       adaptive =
      scene.nonlinear_solver.jacobian_update == JacobianUpdate::adaptive;
    for (const bool keep : {adaptive, false})
      {
        report.residuals.resize(1);
        VectorType r     = predicted_residual;
        const bool known = kinsol_solve(u, tolerance, keep, report, r);
        // Release builds of KINSOL do not report failure: check it here.
        double final_residual = std::numeric_limits<double>::quiet_NaN();
        try
          {
            if (!known)
              assembler.assemble(u, &r, nullptr, zero);
            final_residual = r.linfty_norm();
          }
        catch (const std::exception &)
          {}
        if (report.residuals.back() != final_residual)
          report.residuals.push_back(final_residual);
        report.converged =
          std::isfinite(final_residual) && final_residual <= tolerance;
        if (report.converged || !keep)
          break;
        u = predicted;
        linear_solver.invalidate();
      }
    if (!report.converged)
      {
        u = start;
        linear_solver.invalidate();
      }
    return report;
  }
} // namespace sarcomere
