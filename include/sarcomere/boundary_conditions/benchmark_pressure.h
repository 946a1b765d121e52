// The endocardial pressure of the 2025 cardiac elastodynamics benchmark
// (Arostica et al. 2025, CMAME 435:117485; doc/benchmark_loads.md, L4-L5):
//   dp/dt = -|b(t)| p + sigma_mid [b(t)]+ + sigma_pre [g_pre(t)]+,  p(0) = 0,
//   b = a_pre + alpha_pre g_pre + alpha_mid,
//   a_pre = alpha_max f_pre + alpha_min (1 - f_pre),
//   f_pre = S+(t - t_sys,pre) S-(t - t_dias,pre),  g_pre = S-(t - t_dias,pre),
// solved exactly: p(t) is the integral of the solution operator of this
// linear ODE, with the integral of |b| in closed form (L2) and Gauss
// quadrature for the sigma_pre term.
#ifndef sarcomere_boundary_conditions_benchmark_pressure_h
#define sarcomere_boundary_conditions_benchmark_pressure_h

#include <deal.II/base/parameter_handler.h>

#include <sarcomere/utilities/sigmoid_pulse.h>
#include <sarcomere/utilities/space_time_function.h>

#include <vector>

namespace sarcomere
{
  using namespace dealii;

  // The constants, with the benchmark's values (SI) as defaults.
  struct BenchmarkPressureParameters
  {
    double alpha_max  = 5;     // [1/s]
    double alpha_min  = -30;   // [1/s]
    double alpha_pre  = 5;     // [1/s]
    double alpha_mid  = 1;     // [1/s]
    double sigma_pre  = 7000;  // [Pa]
    double sigma_mid  = 16000; // [Pa]
    double t_sys_pre  = 0.17;  // [s]
    double t_dias_pre = 0.484; // [s]
    double gamma      = 0.005; // [s]

    // The entries, in the current subsection.
    static void
    declare_parameters(ParameterHandler &prm);
    void
    parse_parameters(ParameterHandler &prm);
  };

  class BenchmarkPressure : public TimeFunction
  {
  public:
    // Gauss quadrature with `n_gauss` points on intervals of at most
    // gamma/2 between the sign changes of b (8 points: round-off). Throws,
    // naming `entry`, unless gamma > 0, t_dias,pre > t_sys,pre and every
    // constant is finite.
    BenchmarkPressure(const BenchmarkPressureParameters &parameters,
                      const std::string                 &entry,
                      const unsigned int                 n_gauss = 8);

    // p(t) (0 for t <= 0).
    double
    value(const double t) const override;

    // b(t) and g_pre(t).
    double
    rate(const double t) const;
    double
    preload(const double t) const;

  private:
    // p at t1 from p0 at t0 <= t1, (L5), over the pieces of one sign of b.
    double
    advance(const double p0, const double t0, const double t1) const;

    // The integral of b over [t0, t1] (L2).
    double
    rate_integral(const double t0, const double t1) const;

    const BenchmarkPressureParameters prm;
    const SigmoidPulse                pulse;                       // f_pre
    std::vector<double>               gauss_points, gauss_weights; // on [0, 1]
    std::vector<double> zeros;       // the sign changes of b in [0, end]
    double              spacing;     // of the stored values: gamma/2
    double              end;         // after it, b and g_pre are constant
    std::vector<double> knot_values; // p(k spacing), k spacing <= end
  };
} // namespace sarcomere

#endif
