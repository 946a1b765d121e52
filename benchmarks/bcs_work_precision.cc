// Work-precision of the BCS time schemes at one quadrature point: for both
// schemes and dt = 8 ... 0.25 ms, the maximal error of sigma_1D against the
// IDAS reference of tests/bcs_reference.h (isometric twitch, and oscillating
// fibre strain e1D = 0.05 sin(2 pi t / 0.2 s)), over t in [0, 0.8] s, the
// wall time of the whole 0D run, the cost of one BCSLaw::update() call and
// the mean number of local Newton iterations. Prints a Markdown table, and a
// second one for the plain Crank-Nicolson (trapezoidal) discretisation of
// all three equations, which BCSLaw does not offer (see
// doc/bcs_time_discretisation.md): its errors and its min kc.
//
// Run: ./bcs_work_precision   (from the build directory)
#include <sarcomere/active_laws/bcs_law.h>

#include <chrono>
#include <iostream>

#include "bcs_reference.h"

using namespace sarcomere;
using namespace bcs_reference;

namespace
{
  using Clock = std::chrono::steady_clock;

  double
  seconds_since(const Clock::time_point start)
  {
    return std::chrono::duration<double>(Clock::now() - start).count();
  }

  struct Measurement
  {
    double error, tension_error, run_seconds, ns_per_update, iterations;
  };

  Measurement
  measure(const BCSLaw   &law,
          const Problem  &problem,
          const Solution &reference,
          const double    dt)
  {
    const double reference_step = reference.time[1] - reference.time[0];
    const auto   n_steps =
      static_cast<unsigned int>(std::lround(reference.time.back() / dt));
    const auto &p = problem.parameters;

    // The whole 0D run (commands, updates, bookkeeping), best of 5.
    LawRun run;
    double run_seconds = 1e300;
    for (unsigned int repeat = 0; repeat < 5; ++repeat)
      {
        const auto start = Clock::now();
        run              = run_law(law, problem, dt, n_steps);
        run_seconds      = std::min(run_seconds, seconds_since(start));
      }

    // update(old, e1D, t_n, t_{n+1}, activation) alone, on the states of
    // the run: at least 2e6 calls.
    const BCSActivation   activation = {problem.depolarization_time,
                                        problem.action_potential_duration,
                                        problem.heart_period};
    std::vector<BCSState> states(1, law.initial_state(0., 0., 0.));
    std::vector<double>   strains;
    for (unsigned int n = 0; n < n_steps; ++n)
      {
        const double t0 = n * dt, t1 = (n + 1) * dt;
        strains.push_back(problem.fibre_strain(t1));
        states.push_back(
          law.update(states.back(), strains.back(), t0, t1, activation).state);
      }
    const unsigned int repeats = 1 + 2000000 / n_steps;
    double             sink    = 0;
    const auto         start   = Clock::now();
    for (unsigned int repeat = 0; repeat < repeats; ++repeat)
      for (unsigned int n = 0; n < n_steps; ++n)
        sink +=
          law.update(states[n], strains[n], n * dt, (n + 1) * dt, activation)
            .stress;
    const double ns = 1e9 * seconds_since(start) / (double(repeats) * n_steps);
    if (!std::isfinite(sink))
      std::cerr << "non-finite stress" << std::endl;

    return {
      max_error(run.stress, reference.stress, dt, reference_step, p.sigma0),
      max_error(run.tension, reference.tension, dt, reference_step, p.sigma0),
      run_seconds,
      ns,
      double(run.n_iterations) / run.n_updates};
  }
  // Plain Crank-Nicolson of (B1)-(B3) (all right-hand sides averaged between
  // t_n and t_{n+1}, rates at the mid-point), for comparison only. The scalar
  // equation in ec is solved by bisection to round-off.
  struct PlainState
  {
    double kc = 0, tau = 0, ec = 0, e = 0;
  };

  PlainState
  crank_nicolson(const BCSParameters     &p,
                 const PlainState        &old,
                 const double             e,
                 const ElectricalCommand &c,
                 const double             dt)
  {
    const auto kinetics = [&](const double v, double &kc, double &tau) {
      const double h = 0.5 * dt * (c.abs_u + p.alpha * std::abs(v));
      kc  = (old.kc * (1. - h) + dt * p.n0 * p.k0 * c.pos_u) / (1. + h);
      tau = (old.tau * (1. - h) + 0.5 * dt * v * (kc + old.kc) +
             dt * p.n0 * p.sigma0 * c.pos_u) /
            (1. + h);
    };
    const auto residual = [&](const double delta) {
      double kc, tau;
      kinetics(delta / dt, kc, tau);
      return p.Es * (0.5 * (e + old.e) - old.ec - 0.5 * delta) -
             0.5 * (tau + old.tau) - p.mu * delta / dt;
    };
    // Bracket the root, then bisect.
    double lo = -1e-3, hi = 1e-3;
    while (residual(lo) < 0)
      lo *= 2;
    while (residual(hi) > 0)
      hi *= 2;
    for (unsigned int i = 0; i < 200 && hi - lo > 1e-17; ++i)
      (residual(0.5 * (lo + hi)) > 0 ? lo : hi) = 0.5 * (lo + hi);
    PlainState   next;
    const double delta = 0.5 * (lo + hi);
    kinetics(delta / dt, next.kc, next.tau);
    next.ec = old.ec + delta;
    next.e  = e;
    return next;
  }

  // Max sigma_1D error / sigma0 of plain Crank-Nicolson and its min kc / k0.
  std::pair<double, double>
  measure_crank_nicolson(const Problem  &problem,
                         const Solution &reference,
                         const double    dt)
  {
    const auto  &p       = problem.parameters;
    const double step    = reference.time[1] - reference.time[0];
    const auto   n_steps = std::lround(reference.time.back() / dt);
    const auto   stride  = std::lround(dt / step);
    PlainState   state;
    double       error = 0, min_kc = 0;
    for (long n = 0; n < n_steps; ++n)
      {
        const double t0 = n * dt, t1 = (n + 1) * dt;
        state =
          crank_nicolson(p,
                         state,
                         problem.fibre_strain(t1),
                         electrical_command(t0,
                                            t1,
                                            problem.depolarization_time,
                                            problem.action_potential_duration,
                                            problem.heart_period,
                                            p.katp,
                                            p.krs),
                         dt);
        error  = std::max(error,
                         std::abs(p.Es * (state.e - state.ec) -
                                  reference.stress[(n + 1) * stride]));
        min_kc = std::min(min_kc, state.kc);
      }
    return {error / p.sigma0, min_kc / p.k0};
  }
} // namespace

int
main()
{
  const double              output_step = 2.5e-4;
  const unsigned int        n_outputs   = 3200; // t in [0, 0.8] s
  const std::vector<double> time_steps = {8e-3, 4e-3, 2e-3, 1e-3, 5e-4, 2.5e-4};

  Problem twitch; // Td = 0.1 s, APD = 0.3 s, hp = 0.85 s, e1D = 0
  Problem oscillating      = twitch;
  oscillating.fibre_strain = [](const double t) {
    return 0.05 * std::sin(2. * M_PI * t / 0.2);
  };
  oscillating.fibre_strain_rate = [](const double t) {
    return 0.05 * 2. * M_PI / 0.2 * std::cos(2. * M_PI * t / 0.2);
  };
  const Solution twitch_reference =
    solve(twitch, output_step, n_outputs, Integrator::ida_bdf, 1e-11);
  const Solution oscillating_reference =
    solve(oscillating, output_step, n_outputs, Integrator::ida_bdf, 1e-11);

  std::cout
    << "| scheme | dt [ms] | twitch: sigma_1D error | twitch: tau_c error "
    << "| oscillating: sigma_1D error | 0D run (800 ms) [us] "
    << "| update() [ns] | local Newton its / update |\n"
    << "|---|---|---|---|---|---|---|---|\n";
  for (const auto scheme :
       {BCSTimeScheme::backward_euler, BCSTimeScheme::midpoint})
    {
      const BCSLaw law(twitch.parameters, scheme);
      for (const double dt : time_steps)
        {
          const Measurement a = measure(law, twitch, twitch_reference, dt);
          const Measurement b =
            measure(law, oscillating, oscillating_reference, dt);
          std::cout << "| "
                    << (scheme == BCSTimeScheme::midpoint ? "midpoint" :
                                                            "backward_euler")
                    << " | " << fixed(dt * 1e3, 2) << " | "
                    << scientific(a.error) << " | "
                    << scientific(a.tension_error) << " | "
                    << scientific(b.error) << " | "
                    << fixed(1e6 * a.run_seconds, 0) << " | "
                    << fixed(0.5 * (a.ns_per_update + b.ns_per_update), 0)
                    << " | " << fixed(0.5 * (a.iterations + b.iterations))
                    << " |\n";
        }
    }
  std::cout << "\nPlain Crank-Nicolson (not offered by BCSLaw):\n\n"
            << "| dt [ms] | twitch: sigma_1D error | oscillating: sigma_1D "
            << "error | twitch: min kc / k0 |\n|---|---|---|---|\n";
  for (const double dt : time_steps)
    {
      const auto a = measure_crank_nicolson(twitch, twitch_reference, dt);
      const auto b =
        measure_crank_nicolson(oscillating, oscillating_reference, dt);
      std::cout << "| " << fixed(dt * 1e3, 2) << " | " << scientific(a.first)
                << " | " << scientific(b.first) << " | " << scientific(a.second)
                << " |\n";
    }
  {
    // Steps longer than 2 / krs: the trapezoidal factor (1 - krs dt/2) /
    // (1 + krs dt/2) is negative in relaxation.
    const double   dt = 0.16;
    const Solution coarse =
      solve(twitch, dt, 10, Integrator::ida_bdf, 1e-11); // t in [0, 1.6] s
    const auto cn = measure_crank_nicolson(twitch, coarse, dt);
    const auto be = measure(BCSLaw(twitch.parameters, BCSTimeScheme::midpoint),
                            twitch,
                            coarse,
                            dt);
    std::cout << "\ndt = 160 ms (krs dt = 3.2), twitch over 1.6 s: plain "
                 "Crank-Nicolson min kc / k0 = "
              << scientific(cn.second) << ", sigma_1D error "
              << scientific(cn.first) << "; midpoint (BCSLaw) sigma_1D error "
              << scientific(be.error) << ".\n";
  }
  std::cout << "\nErrors: max over the steps t_n in [0, 0.8] s of |x_n - "
               "x_ref(t_n)| / sigma0. update(): mean over the states of both "
               "runs; 0D run: twitch, best of 5.\n";
}
