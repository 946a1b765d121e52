// electrical_command(): exact step averages of |u| and |u|+ for the command
// (C1) ((E1) of doc/bcs_time_discretisation.md §2) for steps at rest,
// straddling a depolarisation, a repolarisation, the next beat, several beats,
// and for APD = hp, APD = 0 and t1 = t0, against averages of u(t) sampled at
// 10^6 points per step; and is_depolarized() at the switch times.
#include <sarcomere/active_laws/electrical_command.h>

#include "bcs_reference.h"
#include "tests.h"

using namespace sarcomere;
using bcs_reference::fixed;

int
main()
{
  LogInitializer log(6);

  const double katp = 35, krs = 20;
  struct Case
  {
    double t0, t1, Td, APD, hp;
  };
  const std::vector<Case> cases = {
    {0.00, 0.05, 0.1, 0.3, 0.85},   // at rest, before Td
    {0.098, 0.104, 0.1, 0.3, 0.85}, // depolarisation inside the step
    {0.2, 0.3, 0.1, 0.3, 0.85},     // depolarised
    {0.397, 0.405, 0.1, 0.3, 0.85}, // repolarisation inside the step
    {0.9, 1.0, 0.1, 0.3, 0.85},     // next beat starts at 0.95 s
    {0.05, 2.0, 0.1, 0.3, 0.85},    // several beats
    {0.0, 1.0, 0.1, 0.85, 0.85},    // APD = hp: always depolarised after Td
    {0.0, 1.0, 0.1, 0.0, 0.85},     // APD = 0: never depolarised
  };
  double max_difference = 0;
  for (const auto &c : cases)
    {
      check_activation(c.Td, c.APD, c.hp);
      const ElectricalCommand command =
        electrical_command(c.t0, c.t1, c.Td, c.APD, c.hp, katp, krs);
      const unsigned int n     = 1000000;
      double             abs_u = 0, pos_u = 0;
      for (unsigned int i = 0; i < n; ++i)
        {
          const double t = c.t0 + (i + 0.5) * (c.t1 - c.t0) / n;
          const bool   d = is_depolarized(t, c.Td, c.APD, c.hp);
          abs_u += (d ? katp : krs) / n;
          pos_u += (d ? katp : 0.) / n;
        }
      max_difference = std::max({max_difference,
                                 std::abs(command.abs_u - abs_u),
                                 std::abs(command.pos_u - pos_u)});
      deallog << "[" << fixed(c.t0, 3) << ", " << fixed(c.t1, 3)
              << "] s, Td = " << fixed(c.Td) << ", APD = " << fixed(c.APD)
              << ", hp = " << fixed(c.hp)
              << ": mean |u| = " << fixed(command.abs_u, 6)
              << ", mean |u|+ = " << fixed(command.pos_u, 6) << std::endl;
    }
  deallog << "max difference to sampled averages < 1e-4: "
          << (max_difference < 1e-4 ? "yes" : "no") << std::endl;

  // t1 = t0: the instantaneous values.
  const ElectricalCommand at_point =
    electrical_command(0.2, 0.2, 0.1, 0.3, 0.85, katp, krs);
  deallog << "t0 = t1 = 0.2 s: mean |u| = " << fixed(at_point.abs_u, 6)
          << ", mean |u|+ = " << fixed(at_point.pos_u, 6) << std::endl;

  // u switches at Td, Td + APD, Td + hp.
  for (const double t : {0.0999, 0.1, 0.3999, 0.4, 0.9499, 0.95})
    deallog << "depolarised at t = " << fixed(t, 4)
            << " s: " << (is_depolarized(t, 0.1, 0.3, 0.85) ? "yes" : "no")
            << std::endl;
}
