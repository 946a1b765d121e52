#include <sarcomere/solver/time_integrator.h>

namespace sarcomere
{
  TimeIntegrator::TimeIntegrator(const Discretisation &discretisation,
                                 const bool            extrapolate)
    : discretisation(discretisation)
    , extrapolate(extrapolate)
  {}

  void
  TimeIntegrator::initialize(const VectorType &u, const double t)
  {
    discretisation.reinit_owned(u_n);
    discretisation.reinit_owned(u_n_minus_1);
    discretisation.reinit_ghosted(u_n_ghosted);
    u_n         = u;
    u_n_ghosted = u;
    t_n         = t;
    dt_n        = 0;
  }

  double
  TimeIntegrator::extrapolation(const double t_new, const bool allowed) const
  {
    return extrapolate && allowed && dt_n > 0 ? (t_new - t_n) / dt_n : 0.;
  }

  void
  TimeIntegrator::predict(VectorType &u, const double factor) const
  {
    u = u_n;
    if (factor != 0)
      u.sadd(1. + factor, -factor, u_n_minus_1);
  }

  void
  TimeIntegrator::accept(const VectorType &u, const double t)
  {
    u_n_minus_1 = u_n;
    u_n         = u;
    u_n_ghosted = u;
    dt_n        = t - t_n;
    t_n         = t;
  }

  void
  TimeIntegrator::save(StateMap &state) const
  {
    state["time integrator/time"]              = {t_n, dt_n};
    state["time integrator/solution"]          = owned_values(u_n);
    state["time integrator/previous solution"] = owned_values(u_n_minus_1);
  }

  void
  TimeIntegrator::load(const StateMap &state, VectorType &u)
  {
    const auto &time = state_entry(state, "time integrator/time", 2);
    const auto  n    = u_n.locally_owned_size();
    set_owned_values(state_entry(state, "time integrator/solution", n), u);
    initialize(u, time[0]);
    dt_n = time[1];
    set_owned_values(state_entry(state, "time integrator/previous solution", n),
                     u_n_minus_1);
  }
} // namespace sarcomere
