// BCSLaw::update(old, e1D, t_n, t_{n+1}, activation) is continuous in the
// switch times (doc/bcs_time_discretisation.md §2): moving Td or Td + APD by
// +-1e-15 s or +-1e-9 s through t_{n+1} or t_n changes sigma_1D, its tangent
// and the state by O(the shift) only (points of a symmetric mesh whose Td
// differ by one ulp get the same response). Before Td the full law applies
// (u = -krs): under a strain ramp sigma_1D is the damper stress of the
// Hill-Maxwell element, mu de1D/dt (1 - e^{-t Es/mu}), checked against the
// independent IDAS reference of bcs_reference.h.
#include <sarcomere/active_laws/bcs_law.h>

#include "bcs_reference.h"
#include "tests.h"

using namespace sarcomere;
using namespace bcs_reference;

namespace
{
  // Largest difference of two responses: sigma and kc, tau_c relative to
  // sigma0 and k0, the tangent relative to Es, ec absolute.
  double
  difference(const BCSResponse &a, const BCSResponse &b, const BCSParameters &p)
  {
    return std::max(
      {std::abs(a.stress - b.stress) / p.sigma0,
       std::abs(a.dstress_dstrain - b.dstress_dstrain) / p.Es,
       std::abs(a.state.stiffness - b.state.stiffness) / p.k0,
       std::abs(a.state.tension - b.state.tension) / p.sigma0,
       std::abs(a.state.contractile_strain - b.state.contractile_strain)});
  }
} // namespace

int
main()
{
  LogInitializer log(6);

  const double dt = 1e-3, ramp = 0.1; // e1D = ramp t [1/s]
  for (const bool series_element : {true, false})
    for (const auto scheme :
         {BCSTimeScheme::backward_euler, BCSTimeScheme::midpoint})
      {
        BCSParameters p;
        p.series_element = series_element;
        const BCSLaw law(p, scheme);
        const char  *name =
          scheme == BCSTimeScheme::midpoint ? "midpoint" : "backward_euler";
        deallog << name << (series_element ? ", series element" : ", rigid")
                << std::endl;

        // (a) A point at rest under the ramp up to t_n = 0.099 s, then the
        // step [t_n, t_n + dt] with Td at or near t_{n+1}, or at or near t_n.
        const double  t0 = 0.099, t1 = t0 + dt;
        BCSActivation rest{10., 0.3, 0.85};
        BCSState      state = law.initial_state(0., 0., 0.);
        for (unsigned int n = 0; n < 99; ++n)
          state =
            law.update(state, ramp * (n + 1) * dt, n * dt, (n + 1) * dt, rest)
              .state;
        const double e1 = ramp * t1;
        for (const double switch_time : {t1, t0})
          {
            BCSActivation     activation{switch_time, 0.3, 0.85};
            const BCSResponse at = law.update(state, e1, t0, t1, activation);
            for (const double shift : {-1e-9, -1e-15, 1e-15, 1e-9})
              {
                activation.depolarization_time = switch_time + shift;
                const BCSResponse r = law.update(state, e1, t0, t1, activation);
                deallog << "Td = " << (switch_time == t1 ? "t_n+1" : "t_n")
                        << (shift < 0 ? " - " : " + ")
                        << scientific(std::abs(shift), 1)
                        << " s: largest relative change / (katp |shift|) = "
                        << fixed(difference(r, at, p) /
                                   (p.katp * std::abs(shift)),
                                 3)
                        << std::endl;
              }
            // One ulp apart (mirror-symmetric quadrature points).
            activation.depolarization_time = std::nextafter(switch_time, 1.);
            deallog << "Td one ulp later: largest relative change < 1e-14: "
                    << (difference(law.update(state, e1, t0, t1, activation),
                                   at,
                                   p) < 1e-14 ?
                          "yes" :
                          "no")
                    << std::endl;
          }
        // Just before Td the damper stress is present (no jump to 0 at Td).
        deallog << "sigma_1D(t_n+1) before Td / (mu de1D/dt) = "
                << fixed(law.update(state, e1, t0, t1, rest).stress /
                           (p.mu * ramp),
                         6)
                << std::endl;

        // The same through a repolarisation Td + APD = t_{n+1} of an active
        // point (committed state of a twitch at 0.399 s, Td = 0.1 s).
        BCSActivation twitch{0.1, 0.3, 0.85};
        BCSState      active = law.initial_state(0., 0., 0.);
        for (unsigned int n = 0; n < 399; ++n)
          active = law.update(active, 0., n * dt, (n + 1) * dt, twitch).state;
        twitch.action_potential_duration = 0.4 - 0.1;
        const BCSResponse at    = law.update(active, 0., 0.399, 0.4, twitch);
        double            worst = 0;
        for (const double shift : {-1e-9, -1e-15, 1e-15, 1e-9})
          {
            BCSActivation shifted = twitch;
            shifted.action_potential_duration += shift;
            worst = std::max(
              worst,
              difference(law.update(active, 0., 0.399, 0.4, shifted), at, p) /
                (p.katp * std::abs(shift)));
          }
        deallog << "Td + APD = t_n+1 +- 1e-15, 1e-9 s: largest relative change "
                << "/ (katp |shift|) < 10: " << (worst < 10 ? "yes" : "no")
                << std::endl;

        // (b) Before Td: the damper stress under the ramp, against IDAS.
        Problem problem;
        problem.parameters          = p;
        problem.depolarization_time = 0.5;
        problem.fibre_strain        = [=](const double t) { return ramp * t; };
        problem.fibre_strain_rate   = [=](double) { return ramp; };
        const unsigned int n_steps  = 400; // [0, 0.4] s
        const Solution     reference =
          solve(problem, dt, n_steps, Integrator::ida_bdf, 1e-11);
        const LawRun run = run_law(law, problem, dt, n_steps);
        deallog
          << "before Td: sigma_1D(0.4 s) / (mu de1D/dt) = "
          << fixed(run.stress.back() / (p.mu * ramp), 6) << " (reference "
          << fixed(reference.stress.back() / (p.mu * ramp), 6)
          << "), max |sigma_1D - reference| / (mu de1D/dt) = "
          << scientific(
               max_error(run.stress, reference.stress, dt, dt, p.mu * ramp), 2)
          << std::endl;
      }
}
