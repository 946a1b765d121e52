// Observed orders in dt of both schemes of BCSLaw::update(old, e1D, t_n,
// t_{n+1}, activation) when the switches of u fall inside the steps, for the
// isometric twitch and for the oscillating fibre strain
// e1D = 0.05 sin(2 pi t / 0.2 s), with the series element and with a rigid
// one. For each dt = 4 ... 0.25 ms the activation is Td = 0.1 s + 0.37 dt,
// Td + APD = 0.4 s + 0.92 dt: depolarisation 37 % into a step, repolarisation
// 8 % of a step before its end (inside the viscous layer of width mu/Es =
// 23 us for dt <= 0.25 ms), at the same place in the step for every dt, so
// that the error constants do not depend on dt. Maximal errors of sigma_1D,
// tau_c (relative to sigma0) and kc (relative to k0) over t in [0, 0.8] s
// against the independent IDAS reference of bcs_reference.h, computed for
// each activation (doc/bcs_time_discretisation.md §8.1). The mid-point
// scheme must be second order in all three, backward Euler first order in
// sigma_1D.
#include <sarcomere/active_laws/bcs_law.h>

#include "bcs_reference.h"
#include "tests.h"

using namespace sarcomere;
using namespace bcs_reference;

int
main()
{
  LogInitializer log(6);

  const std::vector<double> time_steps = {4e-3, 2e-3, 1e-3, 5e-4, 2.5e-4};
  const double              t_end      = 0.8;
  const double              amplitude = 0.05, omega = 2. * M_PI / 0.2;

  Problem isometric;
  Problem oscillating      = isometric;
  oscillating.fibre_strain = [=](const double t) {
    return amplitude * std::sin(omega * t);
  };
  oscillating.fibre_strain_rate = [=](const double t) {
    return amplitude * omega * std::cos(omega * t);
  };

  for (const bool series_element : {true, false})
    for (const bool moving : {false, true})
      {
        Problem problem                   = moving ? oscillating : isometric;
        problem.parameters.series_element = series_element;
        deallog << (moving ? "oscillating strain" : "isometric twitch")
                << (series_element ? ", series element Es = 3e6 Pa" :
                                     ", rigid series element")
                << ", Td = 0.1 s + 0.37 dt, Td + APD = 0.4 s + 0.92 dt"
                << std::endl;
        for (const auto scheme :
             {BCSTimeScheme::backward_euler, BCSTimeScheme::midpoint})
          {
            const BCSLaw law(problem.parameters, scheme);
            Convergence  c;
            double       reference_difference = 0;
            for (const double dt : time_steps)
              {
                problem.depolarization_time       = 0.1 + 0.37 * dt;
                problem.action_potential_duration = 0.3 + 0.55 * dt;
                const auto n =
                  static_cast<unsigned int>(std::lround(t_end / dt));
                const Solution reference =
                  solve(problem, dt, n, Integrator::ida_bdf, 1e-11);
                if (scheme == BCSTimeScheme::midpoint)
                  {
                    const Solution check =
                      solve(problem, dt, n, Integrator::arkode_sdirk5, 1e-11);
                    for (unsigned int j = 0; j <= n; ++j)
                      reference_difference =
                        std::max(reference_difference,
                                 std::abs(reference.stress[j] -
                                          check.stress[j]) /
                                   problem.parameters.sigma0);
                  }
                const Convergence one =
                  convergence(law, problem, reference, {dt});
                c.time_steps.push_back(dt);
                c.stress_errors.push_back(one.stress_errors[0]);
                c.tension_errors.push_back(one.tension_errors[0]);
                c.stiffness_errors.push_back(one.stiffness_errors[0]);
              }
            const char *name =
              scheme == BCSTimeScheme::midpoint ? "midpoint" : "backward_euler";
            if (scheme == BCSTimeScheme::midpoint && !series_element && !moving)
              {
                // dec/dt = 0: (MP1)-(MP2) are exact on every piece of
                // constant u; the errors are those of the reference.
                double largest = 0;
                for (unsigned int i = 0; i < c.time_steps.size(); ++i)
                  largest = std::max({largest,
                                      c.stress_errors[i],
                                      c.tension_errors[i],
                                      c.stiffness_errors[i]});
                deallog << name << ": exact (all errors < 1e-8): "
                        << (largest < 1e-8 ? "yes" : "no") << std::endl;
              }
            else
              print_convergence(deallog, name, c);
            if (scheme == BCSTimeScheme::midpoint)
              deallog << "reference: max |sigma_BDF - sigma_SDIRK5| / sigma0 "
                      << "< 1e-8: "
                      << (reference_difference < 1e-8 ? "yes" : "no")
                      << std::endl;
          }
      }
}
