// Robustness of the local solve of BCSLaw::update(): 100000 random steps
// with parameters over many orders of magnitude (Es in [1e4, 1e9], mu in
// [1, 1e4], alpha in [0, 1e3], katp, krs in [1, 1e4], dt in [1e-6, 1] s, so
// dt Es / mu from 1e-10 to 1e15), random committed states, commands and
// trial strains, for both schemes; half of the steps through
// update(old, e1D, t_n, t_{n+1}, activation) with random activations (so
// with switches of u anywhere in the steps, several beats for the long ones)
// and a random history of e1D. Every update must converge, return finite
// values and keep kc >= 0.
#include <sarcomere/active_laws/bcs_law.h>

#include <cmath>
#include <random>

#include "tests.h"

using namespace sarcomere;

int
main()
{
  LogInitializer log(6);

  // Portable uniform numbers (std::mt19937_64 is fully specified).
  std::mt19937_64 generator(20240601);
  const auto      uniform = [&](const double a, const double b) {
    return a + (b - a) * double(generator() >> 11) * 0x1.0p-53;
  };
  const auto log_uniform = [&](const double a, const double b) {
    return std::exp(uniform(std::log(a), std::log(b)));
  };

  const unsigned int n_cases     = 100000;
  unsigned int       n_converged = 0, n_valid = 0, max_iterations = 0;
  unsigned long      n_iterations = 0;
  for (unsigned int i = 0; i < n_cases; ++i)
    {
      BCSParameters p;
      p.Es     = log_uniform(1e4, 1e9);
      p.mu     = log_uniform(1, 1e4);
      p.alpha  = uniform(0, 1) < 0.2 ? 0. : log_uniform(1e-2, 1e3);
      p.katp   = log_uniform(1, 1e4);
      p.krs    = log_uniform(1, 1e4);
      p.n0     = uniform(0, 1);
      p.sigma0 = log_uniform(1e3, 1e6);
      p.k0     = log_uniform(1e3, 1e6);
      const BCSLaw law(p,
                       i % 2 == 0 ? BCSTimeScheme::backward_euler :
                                    BCSTimeScheme::midpoint);
      BCSState     old;
      old.stiffness                   = uniform(0, 2) * p.k0;
      old.tension                     = uniform(-1, 2) * p.sigma0;
      old.contractile_strain          = uniform(-0.3, 0.3);
      old.fibre_strain                = uniform(-0.3, 0.3);
      const double            dt      = log_uniform(1e-6, 1);
      const double            theta   = uniform(0, 1);
      const ElectricalCommand command = {theta * p.katp + (1 - theta) * p.krs,
                                         theta * p.katp};
      const bool              with_activation = (i / 2) % 2 == 1;
      const BCSActivation activation = {uniform(0, 1), uniform(0, 0.85), 0.85};
      const double        t0         = uniform(0, 2);
      if (with_activation)
        {
          old.previous_fibre_strain = uniform(-0.3, 0.3);
          old.previous_time_step    = log_uniform(1e-6, 1);
        }
      try
        {
          const double      e = uniform(-0.3, 0.3);
          const BCSResponse r = with_activation ?
                                  law.update(old, e, t0, t0 + dt, activation) :
                                  law.update(old, e, command, dt);
          ++n_converged;
          n_iterations += r.local_iterations;
          max_iterations = std::max(max_iterations, r.local_iterations);
          if (std::isfinite(r.stress) && std::isfinite(r.dstress_dstrain) &&
              std::isfinite(r.state.tension) &&
              std::isfinite(r.state.contractile_strain) &&
              r.state.stiffness >= 0)
            ++n_valid;
        }
      catch (const ExcBCSLocalSolveFailed &)
        {}
    }
  deallog << "converged: " << n_converged << " of " << n_cases << std::endl;
  deallog << "finite, kc >= 0: " << n_valid << " of " << n_cases << std::endl;
  deallog << "max local iterations <= 40: "
          << (max_iterations <= 40 ? "yes" : "no") << std::endl;
  deallog << "mean local iterations < 4: "
          << (double(n_iterations) / n_converged < 4 ? "yes" : "no")
          << std::endl;
}
