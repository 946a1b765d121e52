// Isometric twitch (e1D = 0) of the BCS law with the typical SI parameters of
// doc/bcs_time_discretisation.md §1 and a zero initial state, against an
// independent adaptive BDF solution (IDAS, rtol 1e-11) that is itself checked
// against a 5th-order SDIRK solution (ARKODE). Prints the maximal errors of
// sigma_1D, tau_c and kc over one beat (t in [0, 0.8] s) for both schemes of
// BCSLaw::update(old, e1D, t_n, t_{n+1}, activation) and dt = 8 ... 0.5 ms,
// and the observed orders. Case 1: Td = 0.1 s, APD = 0.3 s, so the switches
// of u fall on step boundaries (except Td for dt = 8 ms); case 2: they never
// do; case 3: case 1 with Es = 1e8 Pa.
#include <sarcomere/active_laws/bcs_law.h>

#include "bcs_reference.h"
#include "tests.h"

using namespace sarcomere;
using namespace bcs_reference;

namespace
{
  const double              output_step = 5e-4; // reference grid [s]
  const unsigned int        n_outputs   = 1600; // t in [0, 0.8] s
  const std::vector<double> time_steps  = {8e-3, 4e-3, 2e-3, 1e-3, 5e-4};

  // Prints the study of both schemes.
  void
  study(const Problem &problem)
  {
    const Solution reference =
      solve(problem, output_step, n_outputs, Integrator::ida_bdf, 1e-11);
    for (const auto scheme :
         {BCSTimeScheme::backward_euler, BCSTimeScheme::midpoint})
      {
        const Convergence result = convergence(
          BCSLaw(problem.parameters, scheme), problem, reference, time_steps);
        print_convergence(deallog,
                          scheme == BCSTimeScheme::midpoint ? "midpoint" :
                                                              "backward_euler",
                          result);
      }
  }

} // namespace

int
main()
{
  LogInitializer log(6);

  Problem        twitch; // e1D = 0, Td = 0.1 s, APD = 0.3 s, hp = 0.85 s
  const Solution reference =
    solve(twitch, output_step, n_outputs, Integrator::ida_bdf, 1e-11);

  // The reference against a solver of another family.
  {
    const Solution check =
      solve(twitch, output_step, n_outputs, Integrator::arkode_sdirk5, 1e-11);
    double difference = 0;
    for (unsigned int j = 0; j < reference.stress.size(); ++j)
      difference =
        std::max(difference, std::abs(reference.stress[j] - check.stress[j]));
    deallog << "reference: max |sigma_BDF - sigma_SDIRK5| / sigma0 < 1e-8: "
            << (difference / twitch.parameters.sigma0 < 1e-8 ? "yes" : "no")
            << std::endl;
  }

  // Physics: plateau n0 sigma0 during depolarisation, decay at rate krs.
  const auto at = [&](const double t) {
    return reference.stress[std::lround(t / output_step)] /
           twitch.parameters.sigma0;
  };
  for (const double t : {0.1, 0.12, 0.15, 0.2, 0.3, 0.4, 0.5, 0.6, 0.8})
    deallog << "reference sigma_1D(" << fixed(t)
            << " s) / sigma0 = " << fixed(at(t), 4) << std::endl;
  deallog << "reference relaxation rate in [0.5, 0.6] s = "
          << fixed(std::log(at(0.5) / at(0.6)) / 0.1, 2)
          << " 1/s (krs = " << fixed(twitch.parameters.krs, 1) << " 1/s)"
          << std::endl;

  deallog
    << "case 1: Td = 0.1 s, APD = 0.3 s (switches on step boundaries, except Td for dt = 8 ms)"
    << std::endl;
  study(twitch);

  deallog
    << "case 2: Td = 0.10037 s, APD = 0.30011 s (switches inside steps, at places that depend on dt; see bcs_switch_orders for fixed places)"
    << std::endl;
  Problem shifted                   = twitch;
  shifted.depolarization_time       = 0.10037;
  shifted.action_potential_duration = 0.30011;
  study(shifted);

  deallog << "case 3: case 1 with a stiffer series element, Es = 1e8 Pa"
          << std::endl;
  Problem stiff       = twitch;
  stiff.parameters.Es = 1e8;
  study(stiff);
}
