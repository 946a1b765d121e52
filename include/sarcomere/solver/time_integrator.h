// The time integrator: the history a step needs and how a step starts.
// Quasi-static (doc/equations.md, section 5): the accepted solution u_n at
// t_n, the one before it for the predictor, and the velocity of the
// dashpots by backward differences, v = (u - u_n)/dt. Laws, boundary terms
// and couplings receive the step (StepInfo) from here as an argument.
#ifndef sarcomere_solver_time_integrator_h
#define sarcomere_solver_time_integrator_h

#include <sarcomere/base/state.h>
#include <sarcomere/solver/discretisation.h>
#include <sarcomere/solver/linear_algebra.h>
#include <sarcomere/solver/step_info.h>

namespace sarcomere
{
  class TimeIntegrator
  {
  public:
    // With `extrapolate` (Nonlinear solver/Predictor = extrapolation), a
    // step starts from u_n + dt_n+1/dt_n (u_n - u_n-1).
    TimeIntegrator(const Discretisation &discretisation,
                   const bool            extrapolate);

    // The accepted state u at time t, with no history before it.
    void
    initialize(const VectorType &u, const double t);

    double
    time() const
    {
      return t_n;
    }
    StepInfo
    step_to(const double t_new) const
    {
      return {t_n, t_new};
    }

    // The extrapolation factor dt_n+1/dt_n for the step to t_new, or 0 if
    // there is no history or `allowed` is false (e.g. a coupling changed
    // its equations).
    double
    extrapolation(const double t_new, const bool allowed) const;

    // The start of Newton's method: u_n + factor (u_n - u_n-1).
    void
    predict(VectorType &u, const double factor) const;

    // u_n with ghost entries: the dashpots' velocity is (u - u_n)/dt.
    const VectorType &
    old_solution() const
    {
      return u_n_ghosted;
    }

    // The step to t ended with u: it becomes u_n.
    void
    accept(const VectorType &u, const double t);

    // The history, under the names "time integrator/...".
    void
    save(StateMap &state) const;
    void
    load(const StateMap &state, VectorType &u);

  private:
    const Discretisation &discretisation;
    const bool            extrapolate;
    double                t_n = 0, dt_n = 0; // dt_n = 0: no history
    VectorType            u_n, u_n_minus_1;  // owned entries
    VectorType            u_n_ghosted;
  };
} // namespace sarcomere

#endif
