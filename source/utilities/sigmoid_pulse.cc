#include <deal.II/base/exceptions.h>

#include <sarcomere/utilities/sigmoid_pulse.h>

#include <algorithm>
#include <cmath>
#include <sstream>

namespace sarcomere
{
  using namespace dealii;

  namespace
  {
    // log(1 + e^x) without overflow or loss of digits.
    double
    softplus(const double x)
    {
      return std::max(x, 0.) + std::log1p(std::exp(-std::abs(x)));
    }
  } // namespace

  double
  smooth_step(const double D, const double width)
  {
    return 0.5 * (1. + std::tanh(D / width));
  }

  double
  smooth_step_integral(const double D0, const double D1, const double width)
  {
    return 0.5 * width *
           (softplus(2. * D1 / width) - softplus(2. * D0 / width));
  }

  SigmoidPulse::SigmoidPulse(const double       t_on,
                             const double       t_off,
                             const double       width,
                             const std::string &entry)
    : t_on(t_on)
    , t_off(t_off)
    , w(width)
    , scale(-1. / std::expm1(-2. * (t_off - t_on) / width))
  {
    std::ostringstream message;
    message << entry << ": the width gamma (" << width
            << ") must be > 0 and the end of the pulse (" << t_off
            << ") after its start (" << t_on << ").";
    AssertThrow(std::isfinite(t_on) && std::isfinite(t_off) &&
                  std::isfinite(width) && width > 0 && t_off > t_on,
                ExcMessage(message.str()));
  }

  double
  SigmoidPulse::value(const double t) const
  {
    return smooth_step(t - t_on, w) * smooth_step(t_off - t, w);
  }

  double
  SigmoidPulse::integral(const double t0, const double t1) const
  {
    return scale * (smooth_step_integral(t0 - t_on, t1 - t_on, w) -
                    smooth_step_integral(t0 - t_off, t1 - t_off, w));
  }

  double
  SigmoidPulse::begin() const
  {
    return t_on - 35. * w;
  }

  double
  SigmoidPulse::end() const
  {
    return t_off + 35. * w;
  }

  std::vector<double>
  sign_changes(const std::function<double(double)> &function,
               const double                         t0,
               const double                         t1,
               const double                         step)
  {
    std::vector<double> result;
    const auto          n =
      static_cast<unsigned int>(std::max(1., std::ceil((t1 - t0) / step)));
    double a = t0, fa = function(a);
    for (unsigned int i = 1; i <= n; ++i)
      {
        const double b  = i == n ? t1 : t0 + (t1 - t0) * i / n;
        const double fb = function(b);
        if ((fa < 0) != (fb < 0))
          {
            // Bisection until the interval is two neighbouring doubles.
            double lo = a, hi = b;
            for (;;)
              {
                const double mid = 0.5 * (lo + hi);
                if (!(mid > lo && mid < hi))
                  break;
                ((function(mid) < 0) == (fa < 0) ? lo : hi) = mid;
              }
            result.push_back(hi);
          }
        a  = b;
        fa = fb;
      }
    return result;
  }
} // namespace sarcomere
