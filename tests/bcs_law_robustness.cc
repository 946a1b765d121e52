// The BCS law at one point: its tangent, the robustness and stability of its
// local solve, the electrical command and the checks of its parameters
// (doc/bcs_time_discretisation.md). Each section below was a test program
// of its own; its lines in the output carry its name.
#include <sarcomere/active_laws/bcs_law.h>
#include <sarcomere/active_laws/electrical_command.h>

#include <cmath>
#include <functional>
#include <limits>
#include <random>
#include <sstream>

#include "bcs_reference.h"
#include "tests.h"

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
namespace tangent_check
{
  using namespace sarcomere;
  using namespace bcs_reference;

  void
  run()
  {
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
                      const double difference =
                        std::abs(r.dstress_dstrain - fd) /
                        std::abs(r.dstress_dstrain);
                      max_relative_difference =
                        std::max(max_relative_difference, difference);
                      const double rate = (r.state.contractile_strain -
                                           state.contractile_strain) /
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
                      const double difference =
                        std::abs(r.dstress_dstrain - fd) /
                        std::abs(r.dstress_dstrain);
                      max_relative_difference =
                        std::max(max_relative_difference, difference);
                      std::ostringstream line;
                      line << std::setprecision(6) << "t = " << fixed(t1, 3)
                           << " s, e1D = " << fixed(e, 4)
                           << ": d sigma/d e1D = " << r.dstress_dstrain
                           << " Pa";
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
} // namespace tangent_check

// Robustness of the local solve of BCSLaw::update(): 100000 random steps
// with parameters over many orders of magnitude (Es in [1e4, 1e9], mu in
// [1, 1e4], alpha in [0, 1e3], katp, krs in [1, 1e4], dt in [1e-6, 1] s, so
// dt Es / mu from 1e-10 to 1e15), random committed states, commands and
// trial strains, for both schemes; half of the steps through
// update(old, e1D, t_n, t_{n+1}, activation) with random activations (so
// with switches of u anywhere in the steps, several beats for the long ones)
// and a random history of e1D. Every update must converge, return finite
// values and keep kc >= 0.
namespace local_solve_check
{
  using namespace sarcomere;

  void
  run()
  {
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
        const BCSActivation     activation      = {uniform(0, 1),
                                                   uniform(0, 0.85),
                                                   0.85};
        const double            t0              = uniform(0, 2);
        if (with_activation)
          {
            old.previous_fibre_strain = uniform(-0.3, 0.3);
            old.previous_time_step    = log_uniform(1e-6, 1);
          }
        try
          {
            const double      e = uniform(-0.3, 0.3);
            const BCSResponse r =
              with_activation ? law.update(old, e, t0, t0 + dt, activation) :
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
} // namespace local_solve_check

// Stability of the implicit BCS schemes (doc/bcs_time_discretisation.md
// §3-§5), through update(old, e1D, t_n, t_{n+1}, activation): two heart
// beats with dt = 1 ms and 10 ms >> mu/Es (dt Es/mu = 43 for Es = 3e6 Pa,
// 1429 and 14286 for Es = 1e8 Pa), steps with large katp dt, and a quick
// release that makes alpha |dec/dt| dt large. Prints max |sigma_1D| / sigma0,
// min kc and whether everything stays finite with kc >= 0; then shows that the
// seed's explicit (forward Euler) update blows up on the first case.
namespace stability_check
{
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
      const auto         &p       = scenario.parameters;
      const auto          n_steps = std::lround(scenario.t_end / scenario.dt);
      BCSState            state   = law.initial_state(0., 0., 0.);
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
                   std::isfinite(state.stiffness) &&
                   std::isfinite(state.tension);
          max_stress    = std::max(max_stress, std::abs(r.stress));
          min_stiffness = std::min(min_stiffness, state.stiffness);
          max_stiffness = std::max(max_stiffness, state.stiffness);
        }
      deallog << (scheme == BCSTimeScheme::midpoint ? "midpoint" :
                                                      "backward_euler")
              << ", " << scenario.name << ": max |sigma_1D| / sigma0 = "
              << fixed(max_stress / p.sigma0, 3)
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

  void
  run()
  {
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
} // namespace stability_check

// electrical_command(): exact step averages of |u| and |u|+ for the command
// (C1) ((E1) of doc/bcs_time_discretisation.md §2) for steps at rest,
// straddling a depolarisation, a repolarisation, the next beat, several beats,
// and for APD = hp, APD = 0 and t1 = t0, against averages of u(t) sampled at
// 10^6 points per step; and is_depolarized() at the switch times.
namespace electrical_command_check
{
  using namespace sarcomere;
  using bcs_reference::fixed;

  void
  run()
  {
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
} // namespace electrical_command_check

// Invalid BCS parameters and activation data give an exception whose message
// names the offending quantity. The messages are ExcMessage texts; they are
// printed with ExceptionBase::print_info(), which gives the message alone
// (what() would add file names and line numbers).
namespace bad_parameters_check
{
  using namespace sarcomere;

  namespace
  {
    void
    expect_exception(const std::function<void()> &f)
    {
      try
        {
          f();
          deallog << "no exception" << std::endl;
        }
      catch (const ExceptionBase &e)
        {
          std::ostringstream text;
          e.print_info(text);
          std::string message = text.str();
          message.erase(0, message.find_first_not_of(' '));
          message.erase(message.find_last_not_of("\n ") + 1);
          deallog << message << std::endl;
        }
    }
  } // namespace

  void
  run()
  {
    const std::vector<std::pair<double BCSParameters::*, double>> invalid = {
      {&BCSParameters::mu, -1},
      {&BCSParameters::mu, 0},
      {&BCSParameters::Es, 0},
      {&BCSParameters::katp, -35},
      {&BCSParameters::krs, 0},
      {&BCSParameters::sigma0, -1.25e5},
      {&BCSParameters::k0, -1},
      {&BCSParameters::alpha, -0.5},
      {&BCSParameters::n0, 1.5},
      {&BCSParameters::n0, -0.1},
      {&BCSParameters::mu, std::numeric_limits<double>::infinity()}};
    for (const auto &[member, value] : invalid)
      expect_exception([member = member, value = value]() {
        BCSParameters p;
        p.*member = value;
        BCSLaw law(p, BCSTimeScheme::midpoint);
      });

    // Valid parameters: no exception.
    expect_exception(
      []() { BCSLaw(BCSParameters(), BCSTimeScheme::midpoint); });

    // Activation data.
    expect_exception([]() { check_activation(0.1, 0.9, 0.85); });
    expect_exception([]() { check_activation(0.1, -0.3, 0.85); });
    expect_exception([]() { check_activation(0.1, 0.3, 0); });
    expect_exception([]() {
      check_activation(std::numeric_limits<double>::infinity(), 0.3, 0.85);
    });
    expect_exception([]() { check_activation(0.1, 0.3, 0.85); });

    // A time step <= 0.
    expect_exception([]() {
      const BCSLaw law(BCSParameters(), BCSTimeScheme::backward_euler);
      law.update(BCSState(), 0., {20., 0.}, 0.);
    });

    // A non-finite trial strain: the local solve reports failure.
    try
      {
        const BCSLaw law(BCSParameters(), BCSTimeScheme::midpoint);
        law.update(BCSState(), std::nan(""), {20., 0.}, 1e-3);
        deallog << "NaN strain: no exception" << std::endl;
      }
    catch (const ExcBCSLocalSolveFailed &)
      {
        deallog << "NaN strain: ExcBCSLocalSolveFailed" << std::endl;
      }
  }
} // namespace bad_parameters_check

int
main()
{
  LogInitializer log(6);
  deallog.push("tangent");
  tangent_check::run();
  deallog.pop();
  deallog.push("local_solve");
  local_solve_check::run();
  deallog.pop();
  deallog.push("stability");
  stability_check::run();
  deallog.pop();
  deallog.push("electrical_command");
  electrical_command_check::run();
  deallog.pop();
  deallog.push("bad_parameters");
  bad_parameters_check::run();
  deallog.pop();
}
