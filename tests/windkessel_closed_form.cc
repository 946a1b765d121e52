// The three-element Windkessel alone against its closed-form solution
// (doc/heartbeat.md, eq. H.4): C dp_c/dt = Q - (p_c - p_ven)/R_p.
// - Constant flow: p_c = p_ven + Q R + (p0 - p_ven - Q R) e^{-t/(R C)}; the
//   scheme is exact for piecewise-constant flow, so the error is round-off
//   for any step.
// - Half-sine ejection Q = Q0 sin(w t) followed by a closed valve (Q = 0),
//   with the step-mean flow (what a ventricle's -(V_{n+1} - V_n)/dt
//   delivers): second order in dt.
#include <sarcomere/couplings/windkessel.h>
#include <sarcomere/utilities/units.h>

#include <cmath>
#include <vector>

#include "tests.h"

using namespace sarcomere;

namespace
{
  using units::mL;
  using units::mmHg;

  const WindkesselParameters parameters{0.045 * mmHg / mL,
                                        0.90 * mmHg / mL,
                                        1.15 * mL / mmHg,
                                        5 * mmHg};
  const double               R   = parameters.peripheral_resistance;
  const double               C   = parameters.compliance;
  const double               tau = R * C;
  const double               p0  = 80 * mmHg;

  // Exact p_c for Q = Q0 sin(w t) on [0, T_e], Q = 0 after.
  double
  exact_half_sine(const double t, const double Q0, const double w)
  {
    const double T_e = M_PI / w;
    // int_0^s e^{-(s - r)/tau} sin(w r) dr
    const auto convolution = [&](const double s) {
      return (std::sin(w * s) / tau - w * std::cos(w * s) +
              w * std::exp(-s / tau)) /
             (1 / (tau * tau) + w * w);
    };
    const double pv = parameters.venous_pressure;
    if (t <= T_e)
      return pv + (p0 - pv) * std::exp(-t / tau) + Q0 / C * convolution(t);
    const double p_end =
      pv + (p0 - pv) * std::exp(-T_e / tau) + Q0 / C * convolution(T_e);
    return pv + (p_end - pv) * std::exp(-(t - T_e) / tau);
  }
} // namespace

int
main()
{
  LogInitializer log(3, false);

  // Constant flow of 300 mL/s for 0.3 s, in steps of several sizes.
  {
    const double Q         = 300 * mL;
    double       max_error = 0;
    for (const double dt : {1e-3, 1e-2, 0.1})
      {
        double p = p0;
        for (double t = 0; t < 0.3 - 1e-12; t += dt)
          p = windkessel_step(parameters, p, dt).compliance_pressure(Q);
        const double exact =
          parameters.venous_pressure + Q * R +
          (p0 - parameters.venous_pressure - Q * R) * std::exp(-0.3 / tau);
        max_error = std::max(max_error, std::abs(p - exact) / exact);
      }
    deallog << "constant flow: max relative error over dt = 1, 10, 100 ms "
            << (max_error < 1e-13 ? "< 1e-13" : "TOO LARGE") << std::endl;
  }

  // Half-sine ejection of 70 mL in 0.3 s, then 0.5 s of diastole.
  {
    const double        T_e = 0.3, w = M_PI / T_e;
    const double        Q0 = 70 * mL * w / 2; // int_0^T_e Q = 2 Q0 / w = 70 mL
    std::vector<double> errors;
    for (const unsigned int n : {50u, 100u, 200u, 400u})
      {
        const double dt = T_e / n;
        double       p = p0, error = 0;
        for (unsigned int k = 0; k < n * 8 / 3; ++k)
          {
            const double t0 = k * dt, t1 = t0 + dt;
            // Step-mean flow: (V(t0) - V(t1)) / dt with V' = -Q.
            const double Q =
              t1 <= T_e + 1e-12 ?
                Q0 * (std::cos(w * t0) - std::cos(w * t1)) / (w * dt) :
                0.;
            p = windkessel_step(parameters, p, dt).compliance_pressure(Q);
            error =
              std::max(error, std::abs(p - exact_half_sine(t1, Q0, w)) / mmHg);
          }
        errors.push_back(error);
        deallog << "half-sine ejection, dt = " << dt * 1e3
                << " ms: max |p_c - exact| = " << error << " mmHg" << std::endl;
      }
    for (unsigned int i = 1; i < errors.size(); ++i)
      {
        const double order = std::log2(errors[i - 1] / errors[i]);
        deallog << "observed order " << order
                << (std::abs(order - 2) < 0.1 ? " (2: yes)" : " (2: NO)")
                << std::endl;
      }
    // Peak aortic pressure of this ejection (a sanity value, mmHg).
    double peak = 0;
    for (double t = 0; t < T_e; t += 1e-4)
      peak = std::max(peak, exact_half_sine(t, Q0, w) / mmHg);
    deallog << "exact peak p_c " << peak << " mmHg" << std::endl;
  }
}
