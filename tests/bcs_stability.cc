// Stability of the implicit BCS schemes (doc/bcs_time_discretisation.md
// §3-§5), through update(old, e1D, t_n, t_{n+1}, activation): two heart
// beats with dt = 1 ms and 10 ms >> mu/Es (dt Es/mu = 43 for Es = 3e6 Pa,
// 1429 and 14286 for Es = 1e8 Pa), steps with large katp dt, and a quick
// release that makes alpha |dec/dt| dt large. Prints max |sigma_1D| / sigma0,
// min kc and whether everything stays finite with kc >= 0; then shows that the
// seed's explicit (forward Euler) update blows up on the first case.
#include <sarcomere/active_laws/bcs_law.h>

#include "bcs_reference.h"
#include "tests.h"

using namespace sarcomere;
using namespace bcs_reference;

namespace
{
  struct Scenario
  {
    std::string                   name;
    BCSParameters                 parameters;
    double                        dt;
    double                        t_end;
    std::function<double(double)> fibre_strain;
  };

  void
  run(const Scenario &scenario, const BCSTimeScheme scheme)
  {
    const BCSLaw        law(scenario.parameters, scheme);
    const auto         &p          = scenario.parameters;
    const auto          n_steps    = std::lround(scenario.t_end / scenario.dt);
    BCSState            state      = law.initial_state(0., 0., 0.);
    const BCSActivation activation = {0.1, 0.3, 0.85};
    double              max_stress = 0, min_stiffness = 0, max_stiffness = 0;
    bool                finite = true;
    for (long n = 0; n < n_steps; ++n)
      {
        const double      t0 = n * scenario.dt, t1 = (n + 1) * scenario.dt;
        const BCSResponse r =
          law.update(state, scenario.fibre_strain(t1), t0, t1, activation);
        state  = r.state;
        finite = finite && std::isfinite(r.stress) &&
                 std::isfinite(r.dstress_dstrain) &&
                 std::isfinite(state.stiffness) && std::isfinite(state.tension);
        max_stress    = std::max(max_stress, std::abs(r.stress));
        min_stiffness = std::min(min_stiffness, state.stiffness);
        max_stiffness = std::max(max_stiffness, state.stiffness);
      }
    deallog << (scheme == BCSTimeScheme::midpoint ? "midpoint" :
                                                    "backward_euler")
            << ", " << scenario.name
            << ": max |sigma_1D| / sigma0 = " << fixed(max_stress / p.sigma0, 3)
            << ", max kc / k0 = " << fixed(max_stiffness / p.k0, 3)
            << ", finite: " << (finite ? "yes" : "no")
            << ", kc >= 0: " << (min_stiffness >= 0 ? "yes" : "no")
            << std::endl;
  }

  // The seed's update: forward Euler of mu dec/dt = Es (e1D - ec) - tau_c
  // (its eq. (3) with tau_c/Es, i.e. (B3)) and of the kc, tau_c equations.
  void
  explicit_update(const BCSParameters &p, const double dt, const double t_end)
  {
    double     kc = 0, tau = 0, ec = 0;
    const auto n_steps = std::lround(t_end / dt);
    for (long n = 0; n < n_steps; ++n)
      {
        const double t0 = n * dt;
        const auto   c =
          electrical_command(t0, t0 + dt, 0.1, 0.3, 0.85, p.katp, p.krs);
        const double rate   = (p.Es * (0. - ec) - tau) / p.mu; // e1D = 0
        const double decay  = c.abs_u + p.alpha * std::abs(rate);
        const double kc_new = kc + dt * (-decay * kc + p.n0 * p.k0 * c.pos_u);
        const double tau_new =
          tau + dt * (-decay * tau + kc * rate + p.n0 * p.sigma0 * c.pos_u);
        ec =
          ec * (1. - dt * p.Es / p.mu) + dt * p.Es / p.mu * (0. - tau / p.Es);
        kc                  = kc_new;
        tau                 = tau_new;
        const double stress = p.Es * (0. - ec);
        if (!std::isfinite(stress) || std::abs(stress) > 1e30)
          {
            deallog << "explicit update, Es = " << scientific(p.Es, 1)
                    << ", dt = 1 ms: |sigma_1D| > 1e30 or not finite at step "
                    << n + 1 << " (t = " << fixed(t0 + dt, 3) << " s, "
                    << std::lround((t0 + dt - 0.1) / dt)
                    << " steps after depolarisation)" << std::endl;
            return;
          }
      }
    deallog << "explicit update stayed bounded" << std::endl;
  }
} // namespace

int
main()
{
  LogInitializer log(6);

  const auto isometric   = [](double) { return 0.; };
  const auto oscillating = [](const double t) {
    return 0.05 * std::sin(2. * M_PI * t / 0.2);
  };
  // Quick release: 5 % shortening within 1 ms at t = 0.3 s (plateau).
  const auto quick_release = [](const double t) {
    return t < 0.3 ? 0. : (t < 0.301 ? -50. * (t - 0.3) : -0.05);
  };

  BCSParameters typical; // Es = 3e6 Pa, mu = 70 Pa s
  BCSParameters stiff         = typical;
  stiff.Es                    = 1e8;
  BCSParameters fast_kinetics = typical;
  fast_kinetics.katp          = 1e4;
  fast_kinetics.krs           = 1e4;
  BCSParameters destruction   = typical;
  destruction.alpha           = 1e4;

  const std::vector<Scenario> scenarios = {
    {"Es = 3e6, dt = 1 ms, isometric", typical, 1e-3, 1.7, isometric},
    {"Es = 1e8, dt = 1 ms, isometric", stiff, 1e-3, 1.7, isometric},
    {"Es = 3e6, dt = 1 ms, oscillating", typical, 1e-3, 1.7, oscillating},
    {"Es = 1e8, dt = 1 ms, oscillating", stiff, 1e-3, 1.7, oscillating},
    {"Es = 1e8, dt = 10 ms (z = 14286), isometric",
     stiff,
     1e-2,
     1.7,
     isometric},
    {"Es = 1e8, dt = 10 ms, oscillating", stiff, 1e-2, 1.7, oscillating},
    {"Es = 3e6, dt = 100 ms (katp dt = 3.5)", typical, 0.1, 1.7, oscillating},
    {"katp = krs = 1e4, dt = 1 ms (katp dt = 10)",
     fast_kinetics,
     1e-3,
     1.7,
     oscillating},
    {"quick release, alpha = 1.5, dt = 1 ms",
     typical,
     1e-3,
     1.7,
     quick_release},
    {"quick release, alpha = 1e4, dt = 1 ms",
     destruction,
     1e-3,
     1.7,
     quick_release}};

  for (const auto &scenario : scenarios)
    for (const auto scheme :
         {BCSTimeScheme::backward_euler, BCSTimeScheme::midpoint})
      run(scenario, scheme);

  explicit_update(typical, 1e-3, 1.7);
  explicit_update(stiff, 1e-3, 1.7);
}
