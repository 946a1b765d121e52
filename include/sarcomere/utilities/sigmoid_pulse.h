// The smooth steps and the pulse of the 2025 cardiac elastodynamics
// benchmark (doc/benchmark_loads.md, eqs. L1-L2): S+(D) = (1 + tanh(D/g))/2,
// S-(D) = 1 - S+(D), the pulse f(t) = S+(t - t_on) S-(t - t_off), and their
// integrals in closed form, with which the loads' linear ODEs are solved
// exactly. Also the sign changes of a function of time.
#ifndef sarcomere_utilities_sigmoid_pulse_h
#define sarcomere_utilities_sigmoid_pulse_h

#include <functional>
#include <string>
#include <vector>

namespace sarcomere
{
  // S+(D) = (1 + tanh(D/width))/2 = 1/(1 + exp(-2 D/width)).
  double
  smooth_step(const double D, const double width);

  // The integral of S+ over [D0, D1] (L2):
  // width/2 (softplus(2 D1/width) - softplus(2 D0/width)).
  double
  smooth_step_integral(const double D0, const double D1, const double width);

  // f(t) = S+(t - t_on) S-(t - t_off) (L1), 0 < f < 1, largest at
  // (t_on + t_off)/2.
  class SigmoidPulse
  {
  public:
    // Throws ExcMessage naming `entry` unless width > 0 and t_off > t_on,
    // all finite.
    SigmoidPulse(const double       t_on,
                 const double       t_off,
                 const double       width,
                 const std::string &entry);

    double
    value(const double t) const;

    // The integral of f over [t0, t1] (L2): with
    // f = (S+(t - t_on) - S+(t - t_off)) / (1 - exp(-2 (t_off - t_on)/width)),
    // the difference of two smooth_step_integral()s.
    double
    integral(const double t0, const double t1) const;

    double
    width() const
    {
      return w;
    }

    // An interval outside which f and both steps are within 1e-30 of 0 or
    // 1: [t_on - 35 width, t_off + 35 width].
    double
    begin() const;
    double
    end() const;

  private:
    double t_on, t_off, w, scale;
  };

  // The times in [t0, t1] at which `function` changes sign, in increasing
  // order: sampled every `step`, each change located by bisection to the
  // last bit. Two changes closer than `step` may be missed.
  std::vector<double>
  sign_changes(const std::function<double(double)> &function,
               const double                         t0,
               const double                         t1,
               const double                         step);
} // namespace sarcomere

#endif
