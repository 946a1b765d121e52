// BCS law under a prescribed oscillating fibre strain
// e1D(t) = 0.05 sin(2 pi t / 0.2 s) (shortening and lengthening at up to
// 1.6 1/s, so dec/dt changes sign many times and the alpha |dec/dt| and
// kc dec/dt terms matter) and the twitch activation Td = 0.1 s, APD = 0.3 s,
// against the independent IDAS reference of bcs_reference.h: maximal errors
// of sigma_1D, tau_c and kc over t in [0, 0.8] s, and observed orders, with
// the series element (Es = 3e6 Pa, mu = 70 Pa s) and with a rigid one.
#include <sarcomere/active_laws/bcs_law.h>

#include "bcs_reference.h"
#include "tests.h"

using namespace sarcomere;
using namespace bcs_reference;

int
main()
{
  LogInitializer log(6);

  const double              output_step = 5e-4;
  const unsigned int        n_outputs   = 1600;
  const std::vector<double> time_steps  = {8e-3, 4e-3, 2e-3, 1e-3, 5e-4};
  const double              amplitude = 0.05, omega = 2. * M_PI / 0.2;

  Problem problem;
  problem.fibre_strain = [=](const double t) {
    return amplitude * std::sin(omega * t);
  };
  problem.fibre_strain_rate = [=](const double t) {
    return amplitude * omega * std::cos(omega * t);
  };

  for (const bool series_element : {true, false})
    {
      problem.parameters.series_element = series_element;
      deallog << (series_element ? "series element Es = 3e6 Pa" :
                                   "rigid series element (ec = e1D)")
              << std::endl;
      const Solution reference =
        solve(problem, output_step, n_outputs, Integrator::ida_bdf, 1e-11);
      if (series_element)
        {
          const Solution check = solve(
            problem, output_step, n_outputs, Integrator::arkode_sdirk5, 1e-11);
          double difference = 0;
          for (unsigned int j = 0; j < reference.stress.size(); ++j)
            difference =
              std::max(difference,
                       std::abs(reference.stress[j] - check.stress[j]));
          deallog << "reference: max |sigma_BDF - sigma_SDIRK5| / sigma0 < "
                  << "1e-8: "
                  << (difference / problem.parameters.sigma0 < 1e-8 ? "yes" :
                                                                      "no")
                  << std::endl;
        }
      for (const double t : {0.05, 0.15, 0.25, 0.35, 0.45})
        deallog << "reference sigma_1D(" << fixed(t) << " s) / sigma0 = "
                << fixed(reference.stress[std::lround(t / output_step)] /
                           problem.parameters.sigma0,
                         4)
                << std::endl;
      for (const auto scheme :
           {BCSTimeScheme::backward_euler, BCSTimeScheme::midpoint})
        print_convergence(deallog,
                          scheme == BCSTimeScheme::midpoint ? "midpoint" :
                                                              "backward_euler",
                          convergence(BCSLaw(problem.parameters, scheme),
                                      problem,
                                      reference,
                                      time_steps));
    }
}
