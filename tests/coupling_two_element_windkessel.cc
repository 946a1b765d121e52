// The worked example of doc/extending.md, the coupling "two-element
// windkessel", on its own: a cavity emptied at the constant flow Q, so
// that the pressure obeys C dp/dt = Q - (p - p_ven)/R with the exact
// solution p(t) = p_ven + Q R + (p0 - p_ven - Q R) exp(-t/(R C)).
// (1) Solving the coupling's equation r(V, p) = 0 at each step gives
// backward Euler: the error against the exact p at t = 1 halves with dt
// (order 1). (2) dr/dV and dr/dp against differences. (3) A saved and
// loaded copy continues with the same numbers.
#include <sarcomere/couplings/coupling.h>

#include <cmath>
#include <iomanip>
#include <sstream>

#include "tests.h"

using namespace sarcomere;

namespace
{
  const double R = 1e8, C = 1e-8, p_ven = 1000, Q = 1e-4, V0 = 1e-4;

  std::string
  number(const double x)
  {
    std::ostringstream out;
    out << std::setprecision(17) << x;
    return out.str();
  }

  std::unique_ptr<Coupling>
  make_coupling()
  {
    ParameterHandler prm;
    declare_coupling_parameters(prm);
    prm.enter_subsection("Circulation");
    prm.set("Model", "two-element windkessel");
    prm.enter_subsection("two-element windkessel");
    prm.set("Resistance", number(R));
    prm.set("Compliance", number(C));
    prm.set("Venous pressure", number(p_ven));
    prm.leave_subsection();
    prm.leave_subsection();
    std::string               name;
    std::unique_ptr<Coupling> coupling = create_coupling(prm, name);
    coupling->initialize({{"lv"}, {V0}, {1.}, 1.});
    return coupling;
  }

  // p after the steps n_begin..n_end - 1 of length dt (t_n = n dt) from the
  // coupling's state at t_n_begin, each solved with one Newton step (r is
  // linear in p).
  double
  advance(Coupling          &coupling,
          const double       dt,
          const unsigned int n_begin,
          const unsigned int n_end)
  {
    std::vector<double> p = coupling.pressure_guess(0.);
    for (unsigned int n = n_begin; n < n_end; ++n)
      {
        coupling.start_step({n * dt, (n + 1) * dt});
        const std::vector<double> V = {V0 - Q * (n + 1) * dt};
        const CouplingEquations   e = coupling.equations(V, p);
        p[0] -= e.residual(0) / e.d_pressure(0, 0);
        coupling.commit(V, p);
      }
    return p[0];
  }
} // namespace

int
main()
{
  LogInitializer log(3);
  const double   exact =
    p_ven + Q * R + (0 - p_ven - Q * R) * std::exp(-1. / (R * C));
  double last = 0;
  for (const double dt : {0.01, 0.005, 0.0025})
    {
      const auto   coupling = make_coupling();
      const double error =
        std::abs(advance(*coupling, dt, 0, std::lround(1 / dt)) - exact);
      deallog << "dt = " << dt
              << ": |p(1) - exact| / exact = " << error / exact;
      if (last > 0)
        deallog << ", observed order " << std::log2(last / error);
      deallog << std::endl;
      last = error;
    }

  // The derivatives of r against central differences.
  const auto coupling = make_coupling();
  coupling->start_step({0, 0.01});
  const std::vector<double> V = {0.9 * V0}, p = {500.};
  const CouplingEquations   e = coupling->equations(V, p);
  const double              h = 1e-3 * V0, k = 1;
  const double dr_dV = (coupling->equations({V[0] + h}, p).residual(0) -
                        coupling->equations({V[0] - h}, p).residual(0)) /
                       (2 * h);
  const double dr_dp = (coupling->equations(V, {p[0] + k}).residual(0) -
                        coupling->equations(V, {p[0] - k}).residual(0)) /
                       (2 * k);
  deallog << "dr/dV against differences: "
          << (std::abs(dr_dV - e.d_volume(0, 0)) <= 1e-8 * std::abs(dr_dV) ?
                "yes" :
                "NO")
          << std::endl
          << "dr/dp against differences: "
          << (std::abs(dr_dp - e.d_pressure(0, 0)) <= 1e-8 ? "yes" : "NO")
          << std::endl;

  // Half way, saved into a fresh copy: the same p(1) to the last bit.
  const auto   a    = make_coupling();
  const double full = advance(*a, 0.01, 0, 100);
  const auto   b    = make_coupling();
  advance(*b, 0.01, 0, 50);
  StateMap state;
  b->save(state);
  const auto c = make_coupling();
  c->load(state);
  deallog << "resumed copy gives the same p(1): "
          << (advance(*c, 0.01, 50, 100) == full ? "yes" : "NO") << std::endl;
}
