// The loads of the 2025 cardiac elastodynamics benchmark
// (doc/benchmark_loads.md) against references coded here from the
// benchmark's definitions alone: classical Runge-Kutta at steps of 2.5 us,
// restarted at the sign changes of the rate (found here by bisection), with
// its own error estimated from the steps of 5 us.
// - active_tension: the reduced BCS law (alpha = 0, k0 = 0, rigid series
//   element, mu = 0, Electrical command = benchmark 2025) through the
//   ActiveLaw interface, dt = 1 ms over [0, 1] s: tau(t) to 1e-10 of its
//   peak; the same under a strain history (no strain dependence).
// - pressure: p(t) to 1e-10 of its peak at the 1 ms grid and between it;
//   the Gauss rule's self-convergence.
// - general_law: the BCS law with its series element and kc driven by a(t):
//   its errors at dt = 4 to 0.5 ms (printed).
// - scene: a one-cell cube run by the executable with Boundary conditions/
//   Pressure source = benchmark 2025 and the reduced law; its
//   applied_pressure and mean_active_stress columns (10 digits) are the
//   references.
#include <sarcomere/active_laws/bcs_active_law.h>
#include <sarcomere/boundary_conditions/benchmark_pressure.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
#include <sstream>

#include "tests.h"

using namespace sarcomere;

namespace
{
  // The benchmark's functions, written out from its definition.
  double
  step_up(const double D)
  {
    return 0.5 * (1. + std::tanh(D / 0.005));
  }

  double
  step_down(const double D)
  {
    return 0.5 * (1. - std::tanh(D / 0.005));
  }

  // a(t) = alpha_max f + alpha_min (1 - f), f = S+(t - t_sys) S-(t - t_dias).
  double
  activation(const double t)
  {
    const double f = step_up(t - 0.16) * step_down(t - 0.484);
    return 5. * f - 30. * (1. - f);
  }

  // b(t) = a_pre + alpha_pre g_pre + alpha_mid and g_pre(t).
  double
  preload(const double t)
  {
    return step_down(t - 0.484);
  }

  double
  pressure_rate(const double t)
  {
    const double f = step_up(t - 0.17) * step_down(t - 0.484);
    return 5. * f - 30. * (1. - f) + 5. * preload(t) + 1.;
  }

  // y' = -|r(t)| y + q(t), y(0) = 0, by classical Runge-Kutta with steps of
  // at most h, restarted at the sign changes of r (where the right-hand
  // side has a kink), at the times `times` (increasing, from 0).
  std::vector<double>
  runge_kutta(const std::function<double(double)> &r,
              const std::function<double(double)> &q,
              const std::vector<double>           &times,
              const double                         h)
  {
    std::vector<double> breaks;
    for (double t = 0; t < times.back(); t += 1e-4)
      if ((r(t) < 0) != (r(t + 1e-4) < 0))
        {
          double lo = t, hi = t + 1e-4;
          for (int i = 0; i < 200; ++i)
            {
              const double mid                        = 0.5 * (lo + hi);
              ((r(mid) < 0) == (r(lo) < 0) ? lo : hi) = mid;
            }
          breaks.push_back(0.5 * (lo + hi));
        }
    const auto rhs = [&](const double t, const double y, const double sign) {
      return -sign * r(t) * y + q(t);
    };
    std::vector<double> result = {0.};
    double              y = 0., t = 0.;
    for (std::size_t k = 1; k < times.size(); ++k)
      {
        std::vector<double> stops;
        for (const double b : breaks)
          if (b > t && b < times[k])
            stops.push_back(b);
        stops.push_back(times[k]);
        for (const double stop : stops)
          {
            // |r| = sign r on [t, stop].
            const double sign = r(0.5 * (t + stop)) > 0 ? 1. : -1.;
            const int    n    = static_cast<int>(std::ceil((stop - t) / h));
            const double dt   = (stop - t) / n;
            for (int i = 0; i < n; ++i)
              {
                const double s  = t + (stop - t) * i / n;
                const double k1 = rhs(s, y, sign);
                const double k2 = rhs(s + dt / 2, y + dt / 2 * k1, sign);
                const double k3 = rhs(s + dt / 2, y + dt / 2 * k2, sign);
                const double k4 = rhs(s + dt, y + dt * k3, sign);
                y += dt / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
              }
            t = stop;
          }
        result.push_back(y);
      }
    return result;
  }

  // The reference at `times` and the largest difference of the steps h and
  // 2h relative to its largest value (the error of the 2h run is about 16
  // times that of the h run).
  std::vector<double>
  reference(const std::function<double(double)> &r,
            const std::function<double(double)> &q,
            const std::vector<double>           &times,
            double                              &estimate)
  {
    const std::vector<double> fine   = runge_kutta(r, q, times, 2.5e-6);
    const std::vector<double> coarse = runge_kutta(r, q, times, 5e-6);
    double                    diff = 0., peak = 0.;
    for (std::size_t k = 0; k < times.size(); ++k)
      {
        diff = std::max(diff, std::abs(fine[k] - coarse[k]));
        peak = std::max(peak, std::abs(fine[k]));
      }
    estimate = diff / peak;
    return fine;
  }

  std::vector<double>
  grid(const double step, const double offset = 0.)
  {
    std::vector<double> times = {0.};
    for (int k = 0; k * step + offset <= 1. + 1e-12; ++k)
      if (k * step + offset > 0)
        times.push_back(k * step + offset);
    return times;
  }

  // max |x - y| / max |y|.
  double
  relative_difference(const std::vector<double> &x,
                      const std::vector<double> &y)
  {
    double diff = 0., peak = 0.;
    for (std::size_t k = 0; k < y.size(); ++k)
      {
        diff = std::max(diff, std::abs(x[k] - y[k]));
        peak = std::max(peak, std::abs(y[k]));
      }
    return diff / peak;
  }

  std::string
  digits(const double value, const int n)
  {
    std::ostringstream s;
    s << std::setprecision(n) << value;
    return s.str();
  }

  std::string
  below(const double value, const double bound)
  {
    return value < bound ? "yes" : "NO (" + std::to_string(value) + ")";
  }

  // The BCS law of `settings` ("entry=value" pairs), through ActiveLaw.
  std::unique_ptr<BCSActiveLaw>
  make_law(const std::vector<std::pair<std::string, std::string>> &settings)
  {
    ParameterHandler prm;
    BCSActiveLaw::declare_parameters(prm);
    for (const auto &[entry, value] : settings)
      {
        const auto slash = entry.find('/');
        if (slash == std::string::npos)
          prm.set(entry, value);
        else
          {
            prm.enter_subsection(entry.substr(0, slash));
            prm.set(entry.substr(slash + 1), value);
            prm.leave_subsection();
          }
      }
    auto law = std::make_unique<BCSActiveLaw>();
    law->parse_parameters(prm);
    return law;
  }

  const std::vector<std::pair<std::string, std::string>> reduced_law = {
    {"alpha", "0"},
    {"k0", "0"},
    {"n0", "1"},
    {"sigma0", "1.5e5"},
    {"Series element", "false"},
    {"mu", "0"},
    {"Electrical command", "benchmark 2025"}};

  // sigma1D at the steps of length dt over [0, 1] s under the fibre strain
  // e1D(t); the largest |d sigma1D/d e1D| in `tangent`.
  std::vector<double>
  run_law(const ActiveLaw                     &law,
          const double                         dt,
          const std::function<double(double)> &strain,
          double                              &tangent)
  {
    ActivePoint         point;
    std::vector<double> state(law.state_names().size()), trial;
    law.initialize(point, state);
    std::vector<double> stress = {0.};
    tangent                    = 0.;
    const int n                = static_cast<int>(std::round(1. / dt));
    for (int k = 1; k <= n; ++k)
      {
        const StepInfo step{(k - 1) * dt, k * dt};
        trial = state;
        const ActiveStress s =
          law.stress(point, state, strain(k * dt), step, &trial);
        state   = trial;
        tangent = std::max(tangent, std::abs(s.dstress_dstrain));
        stress.push_back(s.stress);
      }
    return stress;
  }

  void
  active_tension()
  {
    const auto law = make_law(reduced_law);
    deallog << "uses the Activation subsection: "
            << (law->uses_activation() ? "yes" : "no") << std::endl;
    double     tangent = 0;
    const auto sigma   = run_law(
      *law, 1e-3, [](double) { return 0.; }, tangent);

    double                    estimate = 0;
    const std::vector<double> tau      = reference(
      activation,
      [](const double t) { return 1.5e5 * std::max(activation(t), 0.); },
      grid(1e-3),
      estimate);
    deallog << "reference: steps 5 us and 2.5 us differ by < 1e-12 of the "
               "peak: "
            << below(estimate, 1e-12) << std::endl;
    deallog << "sigma1D = tau to 1e-10 of the peak at the 1001 step times: "
            << below(relative_difference(sigma, tau), 1e-10) << std::endl;
    const auto peak = std::max_element(tau.begin(), tau.end()) - tau.begin();
    deallog << "peak tau on the 1 ms grid: " << digits(tau[peak], 8)
            << " Pa at t = " << peak * 1e-3
            << " s (law: " << digits(sigma[peak], 8) << " Pa)" << std::endl;
    // a(t) > 0 between its sign changes near t_sys and t_dias; the peak of
    // tau is where a(t) turns negative.
    double up_lo = 0.15, up_hi = 0.2, lo = 0.45, hi = 0.5;
    for (int i = 0; i < 100; ++i)
      {
        (activation(0.5 * (up_lo + up_hi)) < 0 ? up_lo : up_hi) =
          0.5 * (up_lo + up_hi);
        (activation(0.5 * (lo + hi)) > 0 ? lo : hi) = 0.5 * (lo + hi);
      }
    deallog << "a(t) > 0 from t = " << digits(up_lo, 8) << " s to "
            << digits(lo, 8) << " s" << std::endl;
    const std::vector<double> at_peak = runge_kutta(
      activation,
      [](const double t) { return 1.5e5 * std::max(activation(t), 0.); },
      {0., lo},
      2.5e-6);
    deallog << "a(t) turns negative at t = " << digits(lo, 8)
            << " s, where tau peaks: " << digits(at_peak.back(), 8) << " Pa"
            << std::endl;
    deallog << "tau at 0.2, 0.4, 0.6, 0.8 s: " << sigma[200] << ' '
            << sigma[400] << ' ' << sigma[600] << ' ' << sigma[800] << " Pa"
            << std::endl;
    deallog << "largest |dsigma1D/de1D|: " << tangent << std::endl;

    // No strain dependence: a strain history changes nothing.
    const auto strained = run_law(
      *law,
      1e-3,
      [](const double t) {
        return 0.05 * std::sin(2. * numbers::PI * t / 0.3);
      },
      tangent);
    deallog << "under e1D = 0.05 sin(2 pi t/0.3 s): the same sigma1D to the "
               "last bit: "
            << (strained == sigma ? "yes" : "NO")
            << ", largest |dsigma1D/de1D|: " << tangent << std::endl;
  }

  void
  pressure()
  {
    const BenchmarkPressureParameters parameters;
    const BenchmarkPressure           p(parameters, "test");
    double                            estimate = 0.;
    const auto                        q        = [](const double t) {
      return 16000. * std::max(pressure_rate(t), 0.) +
             7000. * std::max(preload(t), 0.);
    };
    for (const double offset : {0., 3.7e-4})
      {
        const std::vector<double> times = grid(1e-3, offset);
        const std::vector<double> ref =
          reference(pressure_rate, q, times, estimate);
        std::vector<double> values;
        for (const double t : times)
          values.push_back(p.value(t));
        deallog << "times k ms + " << offset * 1e3
                << " ms: reference steps 5 us and 2.5 us differ by < 1e-12 "
                   "of the peak: "
                << below(estimate, 1e-12)
                << "; p = reference to 1e-10 of the peak: "
                << below(relative_difference(values, ref), 1e-10) << std::endl;
      }

    // b(t) > 0 between its sign changes after t_sys,pre and before
    // t_dias,pre.
    double up_lo = 0.15, up_hi = 0.25, lo = 0.45, hi = 0.5;
    for (int i = 0; i < 100; ++i)
      {
        (pressure_rate(0.5 * (up_lo + up_hi)) < 0 ? up_lo : up_hi) =
          0.5 * (up_lo + up_hi);
        (pressure_rate(0.5 * (lo + hi)) > 0 ? lo : hi) = 0.5 * (lo + hi);
      }
    deallog << "b(t) > 0 from t = " << digits(up_lo, 8) << " s to "
            << digits(lo, 8) << " s" << std::endl;

    // The peak of p: on a grid of 10 us, then by golden-section search.
    double t_peak = 0, p_peak = 0;
    for (double t = 0; t <= 1; t += 1e-5)
      if (p.value(t) > p_peak)
        {
          p_peak = p.value(t);
          t_peak = t;
        }
    double       a = t_peak - 1e-5, b = t_peak + 1e-5;
    const double g = 0.5 * (std::sqrt(5.) - 1.);
    for (int i = 0; i < 60; ++i)
      {
        const double c = b - g * (b - a), d = a + g * (b - a);
        (p.value(c) > p.value(d) ? b : a) = (p.value(c) > p.value(d) ? d : c);
      }
    deallog << "peak p: " << digits(p.value(0.5 * (a + b)), 8)
            << " Pa at t = " << digits(0.5 * (a + b), 8) << " s" << std::endl;
    deallog << "p at 0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.8, 1 s: " << p.value(0.1)
            << ' ' << p.value(0.2) << ' ' << p.value(0.3) << ' ' << p.value(0.4)
            << ' ' << p.value(0.5) << ' ' << p.value(0.6) << ' ' << p.value(0.8)
            << ' ' << p.value(1.) << " Pa" << std::endl;

    // Self-convergence of the Gauss rule (8 points by default) against 16.
    const BenchmarkPressure best(parameters, "test", 16);
    std::vector<double>     reference_values;
    for (const double t : grid(1e-4, 1e-5))
      reference_values.push_back(best.value(t));
    for (const unsigned int n : {1, 2, 3, 4, 6, 8})
      {
        const BenchmarkPressure rule(parameters, "test", n);
        std::vector<double>     values;
        for (const double t : grid(1e-4, 1e-5))
          values.push_back(rule.value(t));
        const double d = relative_difference(values, reference_values);
        deallog << "Gauss points " << n << ": max difference from 16 points "
                << (d < 1e-13 ? std::string("< 1e-13") :
                                [&] {
                                  std::ostringstream s;
                                  s << std::setprecision(1) << std::scientific
                                    << d;
                                  return s.str();
                                }())
                << " of the peak" << std::endl;
      }
  }

  void
  general_law()
  {
    // The law with the series element and kc, alpha = 1.5 (the default) and
    // alpha = 0, driven by a(t), isometric: sigma1D at the steps against
    // dt = 1/64 ms.
    for (const std::string alpha : {"1.5", "0"})
      {
        const auto law     = make_law({{"Electrical command", "benchmark 2025"},
                                       {"sigma0", "1.5e5"},
                                       {"alpha", alpha}});
        double     tangent = 0;
        const auto zero    = [](double) { return 0.; };
        const auto fine    = run_law(*law, 1e-3 / 64, zero, tangent);
        std::ostringstream line;
        line << "alpha = " << alpha << ": sigma1D(0.3 s) = " << fine[19200]
             << " Pa; max error / sigma0 at dt = 4, 2, 1, 0.5 ms:"
             << std::setprecision(2) << std::scientific;
        for (const int n : {250, 500, 1000, 2000})
          {
            const auto sigma = run_law(*law, 1. / n, zero, tangent);
            double     error = 0;
            for (int k = 0; k <= n; ++k)
              error = std::max(error, std::abs(sigma[k] - fine[k * 64000 / n]));
            line << ' ' << error / 1.5e5;
          }
        deallog << line.str() << std::endl;
      }
  }

  void
  scene()
  {
    write_file("benchmark_loads.prm",
               "subsection Mesh\n  set Subdivisions = 1, 1, 1\nend\n"
               "subsection Finite element\n  set Polynomial degree = 1\nend\n"
               "subsection Materials\n  set Passive law = neo-Hooke\n"
               "  subsection neo-Hooke\n    set Shear modulus = 1e6\n"
               "    set Lame lambda = 1e7\n  end\nend\n"
               "subsection Fibres\n  set Direction = 1; 0; 0\nend\n"
               "subsection Active law\n  set Type = BCS\n"
               "  subsection BCS\n    set alpha = 0\n    set k0 = 0\n"
               "    set n0 = 1\n    set sigma0 = 1.5e5\n"
               "    set Series element = false\n    set mu = 0\n"
               "    set Electrical command = benchmark 2025\n  end\nend\n"
               "subsection Boundary conditions\n"
               "  set Dirichlet = 0: x; 2: y; 4: z\n"
               "  set Pressure boundary ids = 1\n"
               "  set Pressure source = benchmark 2025\nend\n"
               "subsection Time\n  set End time = 1\n"
               "  set Time step = 0.01\nend\n"
               "subsection Output\n  set Directory = scene\n"
               "  set Write VTU = false\n  set Print timing = false\nend\n");
    std::string output;
    const int   status = run_sarcomere("benchmark_loads.prm --quiet", output);
    deallog << "scene: exit status " << status << std::endl;
    if (status != 0)
      deallog << output << std::endl;
    auto columns                     = read_statistics("scene/statistics.csv");
    const std::vector<double> &times = columns["time"];
    deallog << "scene: " << times.size() << " rows" << std::endl;
    double     estimate = 0;
    const auto q        = [](const double t) {
      return 16000. * std::max(pressure_rate(t), 0.) +
             7000. * std::max(preload(t), 0.);
    };
    const auto p   = reference(pressure_rate, q, times, estimate);
    const auto tau = reference(
      activation,
      [](const double t) { return 1.5e5 * std::max(activation(t), 0.); },
      times,
      estimate);
    deallog << "scene: applied_pressure = p(t) to 1e-9 of the peak: "
            << below(relative_difference(columns["applied_pressure"], p), 1e-9)
            << std::endl;
    deallog << "scene: mean_active_stress = tau(t) to 1e-9 of the peak: "
            << below(relative_difference(columns["mean_active_stress"], tau),
                     1e-9)
            << std::endl;
  }
} // namespace

int
main()
{
  LogInitializer log(6, /*with_mpi=*/false);
  deallog.push("active_tension");
  active_tension();
  deallog.pop();
  deallog.push("pressure");
  pressure();
  deallog.pop();
  deallog.push("general_law");
  general_law();
  deallog.pop();
  deallog.push("scene");
  scene();
  deallog.pop();
}
