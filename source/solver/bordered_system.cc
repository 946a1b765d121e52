// The bordered system of the coupled cavities (doc/solvers.md, section 5):
// the unknowns (u, p_1 ... p_k), their residual, the Jacobian's product and
// the linear solve by the k x k Schur complement.
#include <deal.II/base/mpi.h>
#include <deal.II/lac/lapack_full_matrix.h>

#include <sarcomere/base/step_failure.h>
#include <sarcomere/couplings/coupling.h>
#include <sarcomere/solver/nonlinear_solver.h>

#include <cmath>
#include <exception>
#include <limits>


namespace sarcomere
{
  std::vector<double>
  NonlinearSolver::cavity_volume_stiffness() const
  {
    std::vector<double> K;
    for (unsigned int k = 0; k < reference_volumes.size(); ++k)
      K.push_back(force_scale / (cavity_area[k] * reference_volumes[k]));
    return K;
  }

  void
  NonlinearSolver::reinit_unknowns(VectorType &x) const
  {
    if (n_cavities() > 0)
      x.reinit(unknowns_partitioning, discretisation.mpi_communicator);
    else
      discretisation.reinit_owned(x);
  }

  void
  NonlinearSolver::extend(const VectorType          &u,
                          const std::vector<double> &p,
                          VectorType                &x) const
  {
    reinit_unknowns(x);
    for (unsigned int b = 0; b < u.n_blocks(); ++b)
      x.block(b) = u.block(b);
    const unsigned int last = x.n_blocks() - 1;
    if (n_cavities() > 0 && x.block(last).locally_owned_size() > 0)
      for (unsigned int k = 0; k < p.size(); ++k)
        x.block(last)(k) = p[k];
    x.compress(VectorOperation::insert);
  }

  std::vector<double>
  NonlinearSolver::split(const VectorType &x, VectorType &u) const
  {
    if (u.n_blocks() != discretisation.dofs_per_block.size())
      discretisation.reinit_owned(u);
    for (unsigned int b = 0; b < u.n_blocks(); ++b)
      u.block(b) = x.block(b);
    std::vector<double> p(n_cavities(), 0.);
    const unsigned int  last = x.n_blocks() - 1;
    if (x.block(last).locally_owned_size() == p.size())
      for (unsigned int k = 0; k < p.size(); ++k)
        p[k] = x.block(last)(k);
    for (double &value : p)
      value = Utilities::MPI::sum(value, discretisation.mpi_communicator);
    return p;
  }

  // F(x): the mechanics residual at u with the cavity pressures p, and the
  // coupling's equations scaled by each cavity's area to a force (H.6).
  void
  NonlinearSolver::evaluate(const VectorType &x, VectorType &F)
  {
    const AffineConstraints<double> &zero = discretisation.zero_constraints;
    if (n_cavities() == 0)
      assembler.assemble(x, &F, nullptr, zero);
    else
      {
        const std::vector<double> p = split(x, u_work);
        assembler.set_cavity_pressures(p);
        assembler.assemble(u_work, &F_work, nullptr, zero);
        const CouplingEquations e =
          coupling->equations(assembler.cavity_volumes(), p);
        std::vector<double> r(p.size());
        for (unsigned int k = 0; k < p.size(); ++k)
          r[k] = cavity_area[k] * e.residual(k);
        extend(F_work, r, F);
      }
    if (!is_finite(F))
      throw StepFailure("the residual is not finite (NaN or infinite): a "
                        "load, a law or the trial state is not finite");
  }

  // J x for x = (du, dp): (K du + sum_l g_l dp_l,
  //                        A_k sum_l (dr_k/dV_l dV_l/du . du + dr_k/dp_l
  //                        dp_l)).
  void
  NonlinearSolver::jacobian_vmult(const VectorType &x, VectorType &y)
  {
    if (n_cavities() == 0)
      {
        matrix.vmult(y, x);
        return;
      }
    const std::vector<double> dp = split(x, u_work);
    matrix.vmult(F_work, u_work);
    for (unsigned int l = 0; l < dp.size(); ++l)
      F_work.add(dp[l], border_load[l]);
    const CouplingEquations e =
      coupling->equations(border_volume, border_pressure);
    std::vector<double> y_p(dp.size(), 0.);
    for (unsigned int l = 0; l < dp.size(); ++l)
      {
        const double dV = border_gradient[l] * u_work;
        for (unsigned int k = 0; k < dp.size(); ++k)
          y_p[k] += e.d_volume(k, l) * dV + e.d_pressure(k, l) * dp[l];
      }
    for (unsigned int k = 0; k < dp.size(); ++k)
      y_p[k] *= cavity_area[k];
    extend(F_work, y_p, y);
  }

  void
  NonlinearSolver::update_jacobian(const VectorType &x, NewtonReport &report)
  {
    linear_solver.invalidate();
    const VectorType *u = &x;
    if (n_cavities() > 0)
      {
        border_pressure = split(x, u_work);
        assembler.set_cavity_pressures(border_pressure);
        u = &u_work;
      }
    assembler.assemble(*u,
                       nullptr,
                       &matrix,
                       discretisation.zero_constraints,
                       linear_solver.needs_pressure_mass() ? &pressure_mass :
                                                             nullptr);
    if (n_cavities() > 0)
      {
        border_volume   = assembler.cavity_volumes();
        border_gradient = assembler.cavity_volume_gradients();
        border_load     = border_gradient;
        for (VectorType &g : border_load)
          g *= -1.;
      }
    factorize_jacobian(report);
  }

  // The factorisation (or preconditioner) of the assembled J, and with
  // cavities K^-1 g_k: one more solve each with the same factorisation.
  void
  NonlinearSolver::factorize_jacobian(NewtonReport &report)
  {
    linear_solver_step(
      [&]() { linear_solver.factorize(matrix, pressure_mass); });
    ++report.jacobian_updates;
    border_solution.resize(n_cavities());
    for (unsigned int k = 0; k < n_cavities(); ++k)
      {
        discretisation.reinit_owned(border_solution[k]);
        report.linear_iterations += linear_solver_step([&]() {
          return linear_solver.solve(border_load[k], border_solution[k], 0.);
        });
      }
  }

  // The bordered system (H.7)
  //   [ K        G ] [du]   [r_u]    G = (g_1 ... g_k),
  //   [ A C^T    D ] [dp] = [r_p],   C = (dV_1/du ... dV_k/du),
  // with A = diag(area) dr/dV and D = diag(area) dr/dp, by block
  // elimination with X = K^-1 G from the Jacobian's update:
  //   x1 = K^-1 r_u,  (D - A C^T X) dp = r_p - A C^T x1,  du = x1 - X dp.
  unsigned int
  NonlinearSolver::linear_solve(const VectorType &rhs,
                                VectorType       &dst,
                                const double      tolerance)
  {
    if (n_cavities() == 0)
      return linear_solver_step(
        [&]() { return linear_solver.solve(rhs, dst, tolerance); });
    const std::vector<double> r_p = split(rhs, F_work);
    discretisation.reinit_owned(u_work);
    const unsigned int iterations = linear_solver_step(
      [&]() { return linear_solver.solve(F_work, u_work, tolerance); });
    const CouplingEquations e =
      coupling->equations(border_volume, border_pressure);
    const unsigned int k = r_p.size();
    // C^T x1 and C^T X.
    std::vector<double> Cx1(k);
    FullMatrix<double>  CX(k, k);
    for (unsigned int m = 0; m < k; ++m)
      {
        Cx1[m] = border_gradient[m] * u_work;
        for (unsigned int l = 0; l < k; ++l)
          CX(m, l) = border_gradient[m] * border_solution[l];
      }
    LAPACKFullMatrix<double> schur(k, k);
    Vector<double>           dp(k);
    for (unsigned int i = 0; i < k; ++i)
      {
        double b = r_p[i];
        for (unsigned int m = 0; m < k; ++m)
          b -= cavity_area[i] * e.d_volume(i, m) * Cx1[m];
        dp(i) = b;
        for (unsigned int l = 0; l < k; ++l)
          {
            double s = cavity_area[i] * e.d_pressure(i, l);
            for (unsigned int m = 0; m < k; ++m)
              s -= cavity_area[i] * e.d_volume(i, m) * CX(m, l);
            schur(i, l) = s;
          }
      }
    if (k == 1)
      {
        // The scalar case without LAPACK, as the formula reads.
        if (!(std::isfinite(schur(0, 0)) && schur(0, 0) != 0))
          throw StepFailure("the bordered cavity system is singular");
        dp(0) /= schur(0, 0);
      }
    else
      {
        schur.compute_lu_factorization();
        schur.solve(dp);
        for (unsigned int i = 0; i < k; ++i)
          if (!std::isfinite(dp(i)))
            throw StepFailure("the bordered cavity system is singular");
      }
    std::vector<double> dp_values(k);
    for (unsigned int l = 0; l < k; ++l)
      {
        u_work.add(-dp(l), border_solution[l]);
        dp_values[l] = dp(l);
      }
    extend(u_work, dp_values, dst);
    return iterations;
  }

  // Predictor for a change of the Dirichlet values g (eq. 4.3): one
  // linearised step K_ff du_f = -R_f - K_fc du_c, du_c = g(t) - u_c, which
  // spreads the boundary increment into the interior (setting only the
  // boundary values could invert the boundary cells). K_fc comes from the
  // cell tangents at u; K_ff may be the kept Jacobian.
} // namespace sarcomere
