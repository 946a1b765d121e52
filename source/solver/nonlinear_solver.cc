#include <deal.II/base/mpi.h>
#include <deal.II/sundials/kinsol.h>

#include <sarcomere/base/step_failure.h>
#include <sarcomere/couplings/coupling.h>
#include <sarcomere/solver/nonlinear_solver.h>
#include <sarcomere/solver/rigid_modes.h>
#include <sarcomere/utilities/input.h>
#include <sarcomere/utilities/stderr_capture.h>

#include <cmath>
#include <exception>
#include <limits>

#include <Epetra_CrsMatrix.h>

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
    assembler.set_cavity_pressures(
      std::vector<double>(assembler.n_coupled_cavities(), 0.));
    assembler.assemble(zero, nullptr, &matrix, d.zero_constraints);
    double                  stiffness = 0;
    types::global_dof_index offset = 0, n_free = 0;
    bool                    finite = true;
    for (unsigned int b = 0; b < d.dofs_per_block.size(); ++b)
      {
        for (const auto i : d.owned_partitioning[b])
          if (!d.zero_constraints.is_constrained(offset + i))
            {
              ++n_free;
              const double a = std::abs(matrix.block(b, b).diag_element(i));
              finite         = finite && std::isfinite(a);
              stiffness      = std::max(stiffness, a);
            }
        offset += d.dofs_per_block[b];
      }
    AssertThrow(Utilities::MPI::sum(n_free, d.mpi_communicator) > 0,
                ExcMessage("Every degree of freedom is fixed by Boundary "
                           "conditions/Dirichlet: there is nothing to solve. "
                           "Check its boundary ids against the mesh's (a mesh "
                           "file whose faces all have id 0 puts them all "
                           "under 0: xyz)."));
    AssertThrow(Utilities::MPI::min(finite ? 1 : 0, d.mpi_communicator) == 1,
                ExcMessage("The Jacobian in the reference configuration is "
                           "not finite (NaN or infinite): a material "
                           "parameter or the mesh size is beyond what double "
                           "precision can hold."));
    stiffness = Utilities::MPI::max(stiffness, d.mpi_communicator);
    // With inertia a free body is a valid problem; quasi-static it is not.
    if (!(scene.materials.density > 0))
      check_rigid_body_modes(d, matrix, stiffness);
    double diameter = 0;
    for (const auto &cell : d.owned_cells())
      diameter = std::max(diameter, cell->diameter());
    diameter    = Utilities::MPI::max(diameter, d.mpi_communicator);
    force_scale = stiffness * diameter;
    AssertThrow(std::isfinite(force_scale) && force_scale > 0,
                ExcMessage(
                  "The force scale of the problem, the largest diagonal "
                  "entry of the Jacobian in the reference configuration (" +
                  format_number(stiffness, 3) +
                  ") times the largest cell diameter (" +
                  format_number(diameter, 3) +
                  "), is not a positive finite number: the mesh size or "
                  "the material parameters are outside what double "
                  "precision can solve, or the material has no stiffness."));
    // The stopping tolerance is an absolute force: on a body much smaller
    // or softer than the scene it was chosen for it would accept the
    // unloaded state as converged (a box of 1e-5 m with the default).
    const double tolerance = scene.nonlinear_solver.kinsol.function_tolerance;
    AssertThrow(tolerance <= 1e-5 * force_scale,
                ExcMessage(
                  "Nonlinear solver/KINSOL/Function norm stopping tolerance "
                  "= " +
                  format_number(tolerance, 3) + " is " +
                  format_number(tolerance / force_scale, 2) +
                  " of the force scale of this scene (" +
                  format_number(force_scale, 3) +
                  ": the nodal force of a unit strain of its stiffest cell), "
                  "so a step would count as converged with strains of that "
                  "order left. Set it at most 1e-5 of the force scale, e.g. " +
                  format_number(1e-8 * force_scale, 2) + "."));
    reference_volumes = assembler.cavity_volumes();
    cavity_area.clear();
    for (unsigned int k = 0; k < reference_volumes.size(); ++k)
      {
        AssertThrow(reference_volumes[k] > 0,
                    ExcMessage("The cavity '" + scene.cavities[k].name +
                               "' of Cavities/Boundary ids has the volume " +
                               std::to_string(reference_volumes[k]) +
                               " <= 0 in the reference configuration: check "
                               "its ids and Cavities/Base points."));
        cavity_area.push_back(std::pow(reference_volumes[k], 2. / 3.));
      }
    if (!reference_volumes.empty())
      {
        // The k pressures: one more block, owned by rank 0.
        unknowns_partitioning = d.owned_partitioning;
        IndexSet pressures(reference_volumes.size());
        if (Utilities::MPI::this_mpi_process(d.mpi_communicator) == 0)
          pressures.add_range(0, reference_volumes.size());
        unknowns_partitioning.push_back(pressures);
      }
  }

  void
  NonlinearSolver::predict(VectorType &u, const std::vector<double> &p)
  {
    AffineConstraints<double> increment =
      discretisation.dirichlet_constraints(assembler.step().t_new);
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
      {
        VectorType x = u;
        if (n_cavities() > 0)
          extend(u, p, x);
        update_jacobian(x, unused);
      }
    VectorType residual;
    assembler.assemble(u, &residual, nullptr, increment, nullptr, true);
    // The constrained rows of the kept K are identity rows: their residual
    // entries are zero, and the constrained increments are set below.
    VectorType minus_du;
    discretisation.reinit_owned(minus_du);
    linear_solver_step(
      [&]() { return linear_solver.solve(residual, minus_du, 0.); });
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
    auto data               = scene.nonlinear_solver.kinsol;
    data.function_tolerance = tolerance;
    // KINSOL sets up the Jacobian every iteration (exact Newton), or only
    // when we ask for it below (adaptive: never by itself).
    data.maximum_setup_calls =
      adaptive ? data.maximum_non_linear_iterations + 1 : 1;
    data.no_init_setup = adaptive && linear_solver.ready();
    SUNDIALS::KINSOL<VectorType> kinsol(data, discretisation.mpi_communicator);

    // An error that is not a StepFailure stops KINSOL (an unrecoverable
    // return value) and is rethrown below.
    std::exception_ptr fatal;
    const auto         guarded = [&](const auto &f, bool &failed) {
      try
        {
          f();
          return 0;
        }
      catch (const StepFailure &exc)
        {
          report.failure = exc.what();
          failed         = true;
          return 1;
        }
      catch (...)
        {
          fatal  = std::current_exception();
          failed = true;
          return -1;
        }
    };

    const double ratio     = scene.nonlinear_solver.slow_convergence_ratio;
    double       last_norm = -1;
    bool         slow      = false; // the last iteration reduced |R| too little
    bool         fresh     = false; // the Jacobian was built at the iterate
    VectorType   last_x;            // the newest iterate
    kinsol.reinit_vector = [&](VectorType &v) { reinit_unknowns(v); };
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
      jacobian_vmult(step, F);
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
      bool      failed = false;
      const int code   = guarded([&]() { evaluate(x, F); }, failed);
      if (failed)
        {
          slow = true;
          return code; // recoverable: e.g. an inverted element in a trial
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
      jacobian_failed = false;
      guarded([&]() { update_jacobian(x, report); }, jacobian_failed);
      fresh = !jacobian_failed;
      return 0;
    };
    kinsol.solve_with_jacobian =
      [&](const VectorType &rhs, VectorType &dst, const double tol) {
        if (fatal)
          return -1;
        bool      failed = false;
        const int code   = guarded(
          [&]() {
            if (adaptive && (!linear_solver.ready() || (slow && !fresh)))
              {
                update_jacobian(last_x, report);
                jacobian_failed = false;
              }
            if (jacobian_failed)
              throw StepFailure(report.failure);
            fresh = false;
            report.linear_iterations += linear_solve(rhs, dst, tol);
            step         = dst;
            step_pending = true;
          },
          failed);
        if (failed)
          linear_solver.invalidate();
        return code;
      };

    // KINSOL prints an error block for trials it then recovers from; kept
    // for the message of a step that finally fails (NewtonReport).
    StderrCapture messages;
    try
      {
        report.iterations += kinsol.solve(u);
      }
    catch (const SUNDIALS::KINSOL<VectorType>::ExcKINSOLError &)
      {
        // KINSOL gave up (thrown in Debug builds only); checked below.
      }
    const std::string said = solver_messages_line(messages.text());
    if (!said.empty())
      report.solver_messages = said;
    if (fatal)
      std::rethrow_exception(fatal);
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
  NonlinearSolver::solve(VectorType &u, std::vector<double> &p)
  {
    NewtonReport     report;
    const VectorType start = u;
    VectorType       x, residual;
    try
      {
        assembler.set_cavity_pressures(p);
        predict(u, p);
        if (n_cavities() > 0)
          extend(u, p, x);
        else
          x = u;
        evaluate(x, residual);
      }
    catch (const StepFailure &exc)
      {
        u = start;
        linear_solver.invalidate();
        report.failure = exc.what();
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
    const auto finish = [&]() {
      if (!report.converged)
        {
          u = start;
          linear_solver.invalidate();
        }
      else if (n_cavities() > 0)
        p = split(x, u);
      else
        u = x;
      return report;
    };
    if (initial_residual <= tolerance)
      {
        report.converged = true;
        return finish();
      }

    // Adaptive updates first; if KINSOL fails with them, exact Newton from
    // the predicted state.
    const VectorType predicted          = x;
    const VectorType predicted_residual = residual;
    const bool       adaptive =
      scene.nonlinear_solver.jacobian_update == JacobianUpdate::adaptive;
    for (const bool keep : {adaptive, false})
      {
        report.residuals.resize(1);
        VectorType r     = predicted_residual;
        const bool known = kinsol_solve(x, tolerance, keep, report, r);
        // Release builds of KINSOL do not report failure: check it here.
        double final_residual = std::numeric_limits<double>::quiet_NaN();
        try
          {
            if (!known)
              evaluate(x, r);
            if (is_finite(r))
              final_residual = r.linfty_norm();
          }
        catch (const StepFailure &exc)
          {
            report.failure = exc.what();
          }
        if (report.residuals.back() != final_residual)
          report.residuals.push_back(final_residual);
        report.converged =
          std::isfinite(final_residual) && final_residual <= tolerance;
        if (report.converged || !keep)
          break;
        x = predicted;
        linear_solver.invalidate();
      }
    if (report.converged)
      report.failure.clear();
    return finish();
  }

  namespace
  {
    // The values of the owned rows of every block of J, row by row: the
    // sparsity pattern is fixed, so the order is the same in every run.
    template <typename Action>
    void
    for_each_value(MatrixType &J, const Action &action)
    {
      for (unsigned int i = 0; i < J.n_block_rows(); ++i)
        for (unsigned int j = 0; j < J.n_block_cols(); ++j)
          {
            auto &block =
              const_cast<Epetra_CrsMatrix &>(J.block(i, j).trilinos_matrix());
            for (int row = 0; row < block.NumMyRows(); ++row)
              {
                int     n       = 0;
                double *values  = nullptr;
                int    *indices = nullptr;
                block.ExtractMyRowView(row, n, values, indices);
                for (int e = 0; e < n; ++e)
                  action(values[e]);
              }
          }
    }
  } // namespace

  void
  NonlinearSolver::save(StateMap &state) const
  {
    state["jacobian/kept"] = {double(linear_solver.ready())};
    if (!linear_solver.ready())
      return;
    std::vector<double> values;
    for_each_value(const_cast<MatrixType &>(matrix),
                   [&](const double &a) { values.push_back(a); });
    state["jacobian/values"] = values;
    if (linear_solver.needs_pressure_mass())
      {
        std::vector<double> mass;
        for (const auto &entry : pressure_mass)
          mass.push_back(entry.value());
        state["jacobian/pressure mass"] = mass;
      }
    state["jacobian/border volume"]   = border_volume;
    state["jacobian/border pressure"] = border_pressure;
    for (unsigned int k = 0; k < border_gradient.size(); ++k)
      state["jacobian/border gradient " + std::to_string(k)] =
        owned_values(border_gradient[k]);
  }

  void
  NonlinearSolver::load(const StateMap &state)
  {
    linear_solver.invalidate();
    if (state_entry(state, "jacobian/kept", 1)[0] == 0)
      return;
    const auto &values = state_entry(state, "jacobian/values");
    std::size_t i      = 0;
    for_each_value(matrix, [&](double &a) {
      AssertThrow(i < values.size(),
                  ExcMessage("--resume: the checkpoint's Jacobian does not "
                             "fit this scene."));
      a = values[i++];
    });
    AssertThrow(i == values.size(),
                ExcMessage("--resume: the checkpoint's Jacobian does not fit "
                           "this scene."));
    if (linear_solver.needs_pressure_mass())
      {
        const auto &mass = state_entry(state,
                                       "jacobian/pressure mass",
                                       pressure_mass.n_nonzero_elements());
        std::size_t m    = 0;
        for (auto &entry : pressure_mass)
          entry.value() = mass[m++];
      }
    const unsigned int k = n_cavities();
    border_volume        = state_entry(state, "jacobian/border volume", k);
    border_pressure      = state_entry(state, "jacobian/border pressure", k);
    border_gradient.resize(k);
    border_load.resize(k);
    for (unsigned int c = 0; c < k; ++c)
      {
        discretisation.reinit_owned(border_gradient[c]);
        set_owned_values(state_entry(state,
                                     "jacobian/border gradient " +
                                       std::to_string(c),
                                     border_gradient[c].locally_owned_size()),
                         border_gradient[c]);
        border_load[c] = border_gradient[c];
        border_load[c] *= -1.;
      }
    NewtonReport unused;
    factorize_jacobian(unused);
  }
} // namespace sarcomere
