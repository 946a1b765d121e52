// BCSLaw::initial_state(): a prescribed initial (kc, tau_c) installed with
// the Hill-Maxwell element in equilibrium, ec = e1D - tau_c/Es ((I1) of
// doc/bcs_time_discretisation.md §9). With e1D held fixed and u = -krs (the
// point is at rest, Td = 1 s), sigma_1D must start continuously at tau_c and
// follow the independent IDAS reference started from the same equilibrium
// state (sigma_1D(0) = tau_c(0)); the state with ec = e1D instead carries no
// series stress at t = 0 and jumps by about tau_c in the first step.
#include <sarcomere/active_laws/bcs_law.h>

#include "bcs_reference.h"
#include "tests.h"

using namespace sarcomere;
using namespace bcs_reference;

int
main()
{
  LogInitializer log(6);

  const double dt = 1e-3, t_end = 0.2, e1D = 0.02;
  Problem      problem;
  problem.depolarization_time = 1.0;
  problem.fibre_strain        = [=](double) { return e1D; };
  problem.initial_stiffness   = 0.5 * problem.parameters.k0;
  problem.initial_tension     = 0.6 * problem.parameters.sigma0;
  const double sigma0         = problem.parameters.sigma0;
  const auto   n_steps = static_cast<unsigned int>(std::lround(t_end / dt));
  const BCSActivation activation = {problem.depolarization_time,
                                    problem.action_potential_duration,
                                    problem.heart_period};

  for (const bool series_element : {true, false})
    {
      problem.parameters.series_element = series_element;
      const Solution reference =
        solve(problem, dt, n_steps, Integrator::ida_bdf, 1e-11);
      for (const auto scheme :
           {BCSTimeScheme::backward_euler, BCSTimeScheme::midpoint})
        {
          const BCSLaw   law(problem.parameters, scheme);
          const BCSState state = law.initial_state(problem.initial_stiffness,
                                                   problem.initial_tension,
                                                   e1D);
          const char    *name =
            scheme == BCSTimeScheme::midpoint ? "midpoint" : "backward_euler";
          deallog << name << (series_element ? ", series element" : ", rigid")
                  << ": initial state kc / k0 = "
                  << fixed(state.stiffness / problem.parameters.k0, 3)
                  << ", tau_c / sigma0 = " << fixed(state.tension / sigma0, 3)
                  << ", (e1D - ec) Es / tau_c = "
                  << fixed((e1D - state.contractile_strain) *
                             problem.parameters.Es / state.tension,
                           6)
                  << std::endl;
          const LawRun run   = run_law(law, problem, dt, n_steps);
          const double first = run.stress[1];
          deallog << name << ": sigma_1D(dt) / tau_c(0) = "
                  << fixed(first / problem.initial_tension, 4) << " (reference "
                  << fixed(reference.stress[1] / problem.initial_tension, 4)
                  << ")" << std::endl;
          deallog
            << name << ": max |sigma_1D - reference| / sigma0 over "
            << "[0, 0.2] s = "
            << scientific(
                 max_error(run.stress, reference.stress, dt, dt, sigma0), 2)
            << ", tau_c: "
            << scientific(
                 max_error(run.tension, reference.tension, dt, dt, sigma0), 2)
            << std::endl;

          if (series_element)
            {
              // The state installed with ec = e1D (not in equilibrium).
              BCSState off_equilibrium           = state;
              off_equilibrium.contractile_strain = e1D;
              const BCSResponse r =
                law.update(off_equilibrium, e1D, 0., dt, activation);
              deallog << name << ": with ec = e1D instead: |sigma_1D(dt) - "
                      << "reference| / tau_c(0) = "
                      << fixed(std::abs(r.stress - reference.stress[1]) /
                                 problem.initial_tension,
                               3)
                      << std::endl;
            }
        }
    }
}
