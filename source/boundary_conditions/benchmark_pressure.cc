#include <deal.II/base/exceptions.h>

#include <deal.II/base/quadrature_lib.h>

#include <sarcomere/boundary_conditions/benchmark_pressure.h>

#include <algorithm>
#include <cmath>

namespace sarcomere
{
  void
  BenchmarkPressureParameters::declare_parameters(ParameterHandler &prm)
  {
    const double max = Patterns::Double::max_double_value;
    const auto   entry =
      [&](const char *name, const char *value, const char *documentation) {
        prm.declare_entry(name,
                          value,
                          Patterns::Double(-max, max),
                          documentation);
      };
    entry("alpha_max", "5", "alpha_max of a_pre(t), in systole [1/time unit].");
    entry("alpha_min",
          "-30",
          "alpha_min of a_pre(t), in diastole [1/time unit].");
    entry("alpha_pre",
          "5",
          "alpha_pre, the weight of g_pre in b(t) [1/time unit].");
    entry("alpha_mid", "1", "alpha_mid, the constant of b(t) [1/time unit].");
    entry("sigma_pre",
          "7000",
          "sigma_pre, the preload's source [stress unit] (7000 Pa).");
    entry("sigma_mid",
          "16000",
          "sigma_mid, the systolic source [stress unit] (16000 Pa).");
    entry("t_sys_pre",
          "0.17",
          "t_sys,pre, the start of the pressure's systole [time unit].");
    entry("t_dias_pre",
          "0.484",
          "t_dias,pre, the start of its diastole, > t_sys,pre [time unit].");
    entry("gamma",
          "0.005",
          "gamma, the width of the tanh steps, > 0 [time unit].");
  }

  void
  BenchmarkPressureParameters::parse_parameters(ParameterHandler &prm)
  {
    alpha_max  = prm.get_double("alpha_max");
    alpha_min  = prm.get_double("alpha_min");
    alpha_pre  = prm.get_double("alpha_pre");
    alpha_mid  = prm.get_double("alpha_mid");
    sigma_pre  = prm.get_double("sigma_pre");
    sigma_mid  = prm.get_double("sigma_mid");
    t_sys_pre  = prm.get_double("t_sys_pre");
    t_dias_pre = prm.get_double("t_dias_pre");
    gamma      = prm.get_double("gamma");
  }

  BenchmarkPressure::BenchmarkPressure(
    const BenchmarkPressureParameters &parameters,
    const std::string                 &entry,
    const unsigned int                 n_gauss)
    : prm(parameters)
    , pulse(parameters.t_sys_pre,
            parameters.t_dias_pre,
            parameters.gamma,
            entry)
    , spacing(parameters.gamma / 2.)
  {
    for (const double c : {prm.alpha_max,
                           prm.alpha_min,
                           prm.alpha_pre,
                           prm.alpha_mid,
                           prm.sigma_pre,
                           prm.sigma_mid})
      AssertThrow(std::isfinite(c),
                  ExcMessage(entry + ": the constants must be finite."));
    const QGauss<1> gauss(n_gauss);
    for (unsigned int j = 0; j < gauss.size(); ++j)
      {
        gauss_points.push_back(gauss.point(j)[0]);
        gauss_weights.push_back(gauss.weight(j));
      }
    // Beyond pulse.end() f_pre and g_pre are 0 to 1e-30: b is constant.
    const auto n_knots =
      static_cast<unsigned int>(std::ceil(std::max(pulse.end(), 0.) / spacing));
    end         = n_knots * spacing;
    zeros       = sign_changes([this](const double t) { return rate(t); },
                         0.,
                         end,
                         prm.gamma / 16.);
    knot_values = {0.};
    for (unsigned int k = 1; k <= n_knots; ++k)
      knot_values.push_back(
        advance(knot_values.back(), (k - 1) * spacing, k * spacing));
  }

  double
  BenchmarkPressure::rate(const double t) const
  {
    const double f = pulse.value(t);
    return prm.alpha_max * f + prm.alpha_min * (1. - f) +
           prm.alpha_pre * preload(t) + prm.alpha_mid;
  }

  double
  BenchmarkPressure::preload(const double t) const
  {
    return smooth_step(prm.t_dias_pre - t, prm.gamma); // S-(t - t_dias,pre)
  }

  double
  BenchmarkPressure::rate_integral(const double t0, const double t1) const
  {
    const double td = prm.t_dias_pre;
    return (prm.alpha_min + prm.alpha_mid) * (t1 - t0) +
           (prm.alpha_max - prm.alpha_min) * pulse.integral(t0, t1) +
           prm.alpha_pre * smooth_step_integral(td - t1, td - t0, prm.gamma);
  }

  double
  BenchmarkPressure::advance(const double p0,
                             const double t0,
                             const double t1) const
  {
    // (L5) on [c, d] where b has one sign s: with B(x, d) = s int_x^d b,
    //   p(d) = p(c) e^{-B(c,d)} + sigma_mid [s > 0] (1 - e^{-B(c,d)})
    //          + sigma_pre int_c^d e^{-B(x,d)} [g_pre(x)]+ dx,
    // the last integral by Gauss quadrature on intervals <= spacing.
    double     p     = p0;
    const auto piece = [&](const double c, const double d) {
      const double s = rate(0.5 * (c + d)) > 0. ? 1. : -1.;
      const auto   m =
        static_cast<unsigned int>(std::max(1., std::ceil((d - c) / spacing)));
      for (unsigned int i = 0; i < m; ++i)
        {
          const double a      = c + (d - c) * i / m;
          const double b      = i + 1 == m ? d : c + (d - c) * (i + 1) / m;
          const double h      = b - a;
          const double B      = s * rate_integral(a, b);
          double       source = 0.;
          for (unsigned int j = 0; j < gauss_points.size(); ++j)
            {
              const double x = a + h * gauss_points[j];
              source += gauss_weights[j] * std::exp(-s * rate_integral(x, b)) *
                        std::max(preload(x), 0.);
            }
          p = p * std::exp(-B) +
              (s > 0. ? -prm.sigma_mid * std::expm1(-B) : 0.) +
              prm.sigma_pre * h * source;
        }
    };
    double t = t0;
    for (const double zero : zeros)
      if (zero > t && zero < t1)
        {
          piece(t, zero);
          t = zero;
        }
    if (t1 > t)
      piece(t, t1);
    return p;
  }

  double
  BenchmarkPressure::value(const double t) const
  {
    if (!(t > 0.))
      return 0.;
    if (t > end)
      {
        // b constant, g_pre = 0: the closed form of (L4) from p(end).
        const double b = rate(end);
        const double E = std::exp(-std::abs(b) * (t - end));
        return knot_values.back() * E +
               (b > 0. ? prm.sigma_mid * (1. - E) : 0.);
      }
    const auto k = std::min<std::size_t>(static_cast<std::size_t>(t / spacing),
                                         knot_values.size() - 1);
    return advance(knot_values[k], k * spacing, t);
  }
} // namespace sarcomere
