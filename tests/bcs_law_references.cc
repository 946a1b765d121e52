// The BCS law at one point against independent references and analysis
// (doc/bcs_time_discretisation.md): each section below was a test program
// of its own; its lines in the output carry its name.
#include <sarcomere/active_laws/bcs_law.h>

#include "bcs_reference.h"
#include "tests.h"

// Isometric twitch (e1D = 0) of the BCS law with the typical SI parameters of
// doc/bcs_time_discretisation.md §1 and a zero initial state, against an
// independent adaptive BDF solution (IDAS, rtol 1e-11) that is itself checked
// against a 5th-order SDIRK solution (ARKODE). Prints the maximal errors of
// sigma_1D, tau_c and kc over one beat (t in [0, 0.8] s) for both schemes of
// BCSLaw::update(old, e1D, t_n, t_{n+1}, activation) and dt = 8 ... 0.5 ms,
// and the observed orders. Case 1: Td = 0.1 s, APD = 0.3 s, so the switches
// of u fall on step boundaries (except Td for dt = 8 ms); case 2: they never
// do; case 3: case 1 with Es = 1e8 Pa.
namespace reference_twitch_check
{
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
                            scheme == BCSTimeScheme::midpoint ?
                              "midpoint" :
                              "backward_euler",
                            result);
        }
    }

  } // namespace

  void
  run()
  {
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
} // namespace reference_twitch_check

// BCS law under a prescribed oscillating fibre strain
// e1D(t) = 0.05 sin(2 pi t / 0.2 s) (shortening and lengthening at up to
// 1.6 1/s, so dec/dt changes sign many times and the alpha |dec/dt| and
// kc dec/dt terms matter) and the twitch activation Td = 0.1 s, APD = 0.3 s,
// against the independent IDAS reference of bcs_reference.h: maximal errors
// of sigma_1D, tau_c and kc over t in [0, 0.8] s, and observed orders, with
// the series element (Es = 3e6 Pa, mu = 70 Pa s) and with a rigid one.
namespace reference_oscillating_check
{
  using namespace sarcomere;
  using namespace bcs_reference;

  void
  run()
  {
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
            const Solution check      = solve(problem,
                                         output_step,
                                         n_outputs,
                                         Integrator::arkode_sdirk5,
                                         1e-11);
            double         difference = 0;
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
                            scheme == BCSTimeScheme::midpoint ?
                              "midpoint" :
                              "backward_euler",
                            convergence(BCSLaw(problem.parameters, scheme),
                                        problem,
                                        reference,
                                        time_steps));
      }
  }
} // namespace reference_oscillating_check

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
namespace switch_orders_check
{
  using namespace sarcomere;
  using namespace bcs_reference;

  void
  run()
  {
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
              const char *name = scheme == BCSTimeScheme::midpoint ?
                                   "midpoint" :
                                   "backward_euler";
              if (scheme == BCSTimeScheme::midpoint && !series_element &&
                  !moving)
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
} // namespace switch_orders_check

// BCSLaw::initial_state(): a prescribed initial (kc, tau_c) installed with
// the Hill-Maxwell element in equilibrium, ec = e1D - tau_c/Es ((I1) of
// doc/bcs_time_discretisation.md §9). With e1D held fixed and u = -krs (the
// point is at rest, Td = 1 s), sigma_1D must start continuously at tau_c and
// follow the independent IDAS reference started from the same equilibrium
// state (sigma_1D(0) = tau_c(0)); the state with ec = e1D instead carries no
// series stress at t = 0 and jumps by about tau_c in the first step.
namespace initial_state_check
{
  using namespace sarcomere;
  using namespace bcs_reference;

  void
  run()
  {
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
                    << fixed(first / problem.initial_tension, 4)
                    << " (reference "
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
} // namespace initial_state_check

// BCSLaw::update(old, e1D, t_n, t_{n+1}, activation) is continuous in the
// switch times (doc/bcs_time_discretisation.md §2): moving Td or Td + APD by
// +-1e-15 s or +-1e-9 s through t_{n+1} or t_n changes sigma_1D, its tangent
// and the state by O(the shift) only (points of a symmetric mesh whose Td
// differ by one ulp get the same response). Before Td the full law applies
// (u = -krs): under a strain ramp sigma_1D is the damper stress of the
// Hill-Maxwell element, mu de1D/dt (1 - e^{-t Es/mu}), checked against the
// independent IDAS reference of bcs_reference.h.
namespace activation_continuity_check
{
  using namespace sarcomere;
  using namespace bcs_reference;

  namespace
  {
    // Largest difference of two responses: sigma and kc, tau_c relative to
    // sigma0 and k0, the tangent relative to Es, ec absolute.
    double
    difference(const BCSResponse   &a,
               const BCSResponse   &b,
               const BCSParameters &p)
    {
      return std::max(
        {std::abs(a.stress - b.stress) / p.sigma0,
         std::abs(a.dstress_dstrain - b.dstress_dstrain) / p.Es,
         std::abs(a.state.stiffness - b.state.stiffness) / p.k0,
         std::abs(a.state.tension - b.state.tension) / p.sigma0,
         std::abs(a.state.contractile_strain - b.state.contractile_strain)});
    }
  } // namespace

  void
  run()
  {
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
                  const BCSResponse r =
                    law.update(state, e1, t0, t1, activation);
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
          deallog
            << "Td + APD = t_n+1 +- 1e-15, 1e-9 s: largest relative change "
            << "/ (katp |shift|) < 10: " << (worst < 10 ? "yes" : "no")
            << std::endl;

          // (b) Before Td: the damper stress under the ramp, against IDAS.
          Problem problem;
          problem.parameters          = p;
          problem.depolarization_time = 0.5;
          problem.fibre_strain       = [=](const double t) { return ramp * t; };
          problem.fibre_strain_rate  = [=](double) { return ramp; };
          const unsigned int n_steps = 400; // [0, 0.4] s
          const Solution     reference =
            solve(problem, dt, n_steps, Integrator::ida_bdf, 1e-11);
          const LawRun run = run_law(law, problem, dt, n_steps);
          deallog << "before Td: sigma_1D(0.4 s) / (mu de1D/dt) = "
                  << fixed(run.stress.back() / (p.mu * ramp), 6)
                  << " (reference "
                  << fixed(reference.stress.back() / (p.mu * ramp), 6)
                  << "), max |sigma_1D - reference| / (mu de1D/dt) = "
                  << scientific(max_error(run.stress,
                                          reference.stress,
                                          dt,
                                          dt,
                                          p.mu * ramp),
                                2)
                  << std::endl;
        }
  }
} // namespace activation_continuity_check

int
main()
{
  LogInitializer log(6);
  deallog.push("reference_twitch");
  reference_twitch_check::run();
  deallog.pop();
  deallog.push("reference_oscillating");
  reference_oscillating_check::run();
  deallog.pop();
  deallog.push("switch_orders");
  switch_orders_check::run();
  deallog.pop();
  deallog.push("initial_state");
  initial_state_check::run();
  deallog.pop();
  deallog.push("activation_continuity");
  activation_continuity_check::run();
  deallog.pop();
}
