// The tangent d sigma_1D / d e1D returned by BCSLaw::update() against central
// finite differences of update() itself, at states met along an oscillating
// fibre strain during a twitch (contraction, plateau, relaxation, with
// shortening and with lengthening), at trial strains off the path (as in the
// global Newton iteration), for both schemes, with and without the series
// element. Also checks that the local residual is decreasing in ec. Second
// part: the same for update(old, e1D, t_n, t_{n+1}, activation) with
// Td = 0.10037 s and Td + APD = 0.40048 s inside steps, at steps before Td,
// containing Td, on the plateau, containing the repolarisation and in
// relaxation (the states of that run, which carry the history of e1D used by
// the mid-point scheme).
#include <sarcomere/active_laws/bcs_law.h>

#include "bcs_reference.h"
#include "tests.h"

using namespace sarcomere;
using namespace bcs_reference;

int
main()
{
  LogInitializer log(6);

  const double dt = 1e-3, Td = 0.1, APD = 0.3, hp = 0.85;
  const auto   fibre_strain = [](const double t) {
    return 0.05 * std::sin(2. * M_PI * t / 0.2);
  };
  // Times (end of the step) and offsets of the trial strain from the path.
  const std::vector<double> times   = {0.12, 0.2, 0.32, 0.42, 0.5, 0.6};
  const std::vector<double> offsets = {0., -0.01, 0.004};

  double max_relative_difference = 0;
  bool   monotone                = true;
  for (const bool series_element : {true, false})
    for (const auto scheme :
         {BCSTimeScheme::backward_euler, BCSTimeScheme::midpoint})
      {
        BCSParameters p;
        p.series_element = series_element;
        const BCSLaw law(p, scheme);
        deallog << (scheme == BCSTimeScheme::midpoint ? "midpoint" :
                                                        "backward_euler")
                << (series_element ? ", series element" : ", rigid")
                << std::endl;
        BCSState     state;
        unsigned int next = 0;
        for (unsigned int n = 0; next < times.size(); ++n)
          {
            const double t0 = n * dt, t1 = (n + 1) * dt;
            const auto   command =
              electrical_command(t0, t1, Td, APD, hp, p.katp, p.krs);
            if (std::abs(t1 - times[next]) < 1e-9 * dt)
              {
                for (const double offset : offsets)
                  {
                    const double      e = fibre_strain(t1) + offset;
                    const double      h = 1e-6;
                    const BCSResponse r = law.update(state, e, command, dt);
                    const double      fd =
                      (law.update(state, e + h, command, dt).stress -
                       law.update(state, e - h, command, dt).stress) /
                      (2. * h);
                    const double difference = std::abs(r.dstress_dstrain - fd) /
                                              std::abs(r.dstress_dstrain);
                    max_relative_difference =
                      std::max(max_relative_difference, difference);
                    const double rate =
                      (r.state.contractile_strain - state.contractile_strain) /
                      dt;
                    std::ostringstream line;
                    line << std::setprecision(6) << "t = " << fixed(t1)
                         << " s, e1D = " << fixed(e, 4)
                         << ", dec/dt = " << fixed(rate, 3)
                         << " 1/s: d sigma/d e1D = " << r.dstress_dstrain
                         << " Pa";
                    deallog << line.str() << std::endl;

                    // R(ec) decreasing on a wide range around the solution.
                    if (series_element)
                      {
                        const double ec = r.state.contractile_strain;
                        double       previous =
                          std::numeric_limits<double>::infinity();
                        for (int k = -200; k <= 200; ++k)
                          {
                            const double value = law.local_residual(
                              state, e, command, dt, ec + 1e-3 * k / 20.);
                            monotone = monotone && value < previous;
                            previous = value;
                          }
                      }
                  }
                ++next;
              }
            state = law.update(state, fibre_strain(t1), command, dt).state;
          }
      }
  // update(old, e1D, t_n, t_{n+1}, activation).
  const BCSActivation       activation = {0.10037, 0.30011, hp};
  const std::vector<double> new_times  = {0.05, 0.101, 0.2, 0.401, 0.5};
  for (const bool series_element : {true, false})
    for (const auto scheme :
         {BCSTimeScheme::backward_euler, BCSTimeScheme::midpoint})
      {
        BCSParameters p;
        p.series_element = series_element;
        const BCSLaw law(p, scheme);
        deallog << "update(t_n, t_n+1, activation): "
                << (scheme == BCSTimeScheme::midpoint ? "midpoint" :
                                                        "backward_euler")
                << (series_element ? ", series element" : ", rigid")
                << std::endl;
        BCSState     state = law.initial_state(0., 0., 0.);
        unsigned int next  = 0;
        for (unsigned int n = 0; next < new_times.size(); ++n)
          {
            const double t0 = n * dt, t1 = (n + 1) * dt;
            if (std::abs(t1 - new_times[next]) < 1e-9 * dt)
              {
                for (const double offset : offsets)
                  {
                    const double      e = fibre_strain(t1) + offset;
                    const double      h = 1e-6;
                    const BCSResponse r =
                      law.update(state, e, t0, t1, activation);
                    const double fd =
                      (law.update(state, e + h, t0, t1, activation).stress -
                       law.update(state, e - h, t0, t1, activation).stress) /
                      (2. * h);
                    const double difference = std::abs(r.dstress_dstrain - fd) /
                                              std::abs(r.dstress_dstrain);
                    max_relative_difference =
                      std::max(max_relative_difference, difference);
                    std::ostringstream line;
                    line << std::setprecision(6) << "t = " << fixed(t1, 3)
                         << " s, e1D = " << fixed(e, 4)
                         << ": d sigma/d e1D = " << r.dstress_dstrain << " Pa";
                    deallog << line.str() << std::endl;
                    if (series_element)
                      {
                        const double ec = r.state.contractile_strain;
                        double       previous =
                          std::numeric_limits<double>::infinity();
                        for (int k = -200; k <= 200; ++k)
                          {
                            const double value =
                              law.local_residual(state,
                                                 e,
                                                 t0,
                                                 t1,
                                                 activation,
                                                 ec + 1e-3 * k / 20.);
                            monotone = monotone && value < previous;
                            previous = value;
                          }
                      }
                  }
                ++next;
              }
            state =
              law.update(state, fibre_strain(t1), t0, t1, activation).state;
          }
      }
  deallog << "max relative difference to central differences < 1e-6: "
          << (max_relative_difference < 1e-6 ? "yes" : "no") << std::endl;
  deallog << "local residual decreasing in ec (ec +- 0.01, 401 points): "
          << (monotone ? "yes" : "no") << std::endl;
}
