#include <deal.II/base/exceptions.h>

#include <sarcomere/active_laws/electrical_command.h>

#include <algorithm>
#include <cmath>
#include <sstream>

namespace sarcomere
{
  using namespace dealii;

  namespace
  {
    // Time spent depolarised in [Td, t]: the measure of
    // {s <= t : s >= Td, ((s - Td) mod hp) < APD}. Non-decreasing and
    // continuous in t, so the depolarised time in [t0, t1] is
    // depolarized_time(t1) - depolarized_time(t0).
    double
    depolarized_time(const double t,
                     const double Td,
                     const double APD,
                     const double hp)
    {
      if (t <= Td)
        return 0.;
      const double s     = t - Td;
      const double beats = std::floor(s / hp);
      // The remainder is clamped against round-off in floor(s / hp).
      const double r = std::min(std::max(s - beats * hp, 0.), hp);
      return beats * APD + std::min(r, APD);
    }
  } // namespace



  void
  check_activation(const double depolarization_time,
                   const double action_potential_duration,
                   const double heart_period)
  {
    const auto fail = [](const std::string &text) {
      AssertThrow(false, ExcMessage(text));
    };
    if (!std::isfinite(depolarization_time))
      {
        std::ostringstream text;
        text << "depolarization time (" << depolarization_time
             << " s) must be a finite number";
        fail(text.str());
      }
    if (!(heart_period > 0) || !std::isfinite(heart_period))
      {
        std::ostringstream text;
        text << "heart period (" << heart_period << " s) must be > 0";
        fail(text.str());
      }
    if (!(action_potential_duration >= 0))
      {
        std::ostringstream text;
        text << "action potential duration (" << action_potential_duration
             << " s) must be >= 0";
        fail(text.str());
      }
    if (!(action_potential_duration <= heart_period))
      {
        std::ostringstream text;
        text << "action potential duration (" << action_potential_duration
             << " s) must not exceed the heart period (" << heart_period
             << " s)";
        fail(text.str());
      }
  }



  SigmoidCommand::SigmoidCommand(const double       alpha_max,
                                 const double       alpha_min,
                                 const double       t_sys,
                                 const double       t_dias,
                                 const double       gamma,
                                 const std::string &entry)
    : alpha_max(alpha_max)
    , alpha_min(alpha_min)
    , pulse(t_sys, t_dias, gamma, entry)
  {
    AssertThrow(std::isfinite(alpha_max) && std::isfinite(alpha_min),
                ExcMessage(entry + ": alpha_max and alpha_min must be finite "
                                   "numbers."));
    // Outside [begin, end] a = alpha_min to round-off: no sign change.
    zeros = sign_changes([this](const double t) { return value(t); },
                         pulse.begin(),
                         pulse.end(),
                         gamma / 16.);
  }



  double
  SigmoidCommand::value(const double t) const
  {
    const double f = pulse.value(t);
    return alpha_max * f + alpha_min * (1. - f);
  }



  CommandSegment
  SigmoidCommand::segment(const double t0, const double t1) const
  {
    // (L2): the mean of a over [t0, t1]; a has one sign there, that of its
    // value in the middle, so the mean of |a| is |mean of a|.
    const double h = t1 - t0;
    const double mean =
      alpha_min + (alpha_max - alpha_min) * pulse.integral(t0, t1) / h;
    const bool   positive = value(t0 + 0.5 * h) > 0.;
    const double end      = value(t1);
    return {h,
            std::abs(mean),
            positive ? std::abs(mean) : 0.,
            std::abs(end),
            std::max(end, 0.)};
  }



  bool
  is_depolarized(const double t,
                 const double depolarization_time,
                 const double action_potential_duration,
                 const double heart_period)
  {
    if (t < depolarization_time)
      return false;
    const double s = t - depolarization_time;
    const double r = s - std::floor(s / heart_period) * heart_period;
    return r < action_potential_duration;
  }



  ElectricalCommand
  electrical_command(const double t0,
                     const double t1,
                     const double depolarization_time,
                     const double action_potential_duration,
                     const double heart_period,
                     const double katp,
                     const double krs)
  {
    Assert(t1 >= t0, ExcMessage("electrical_command: needs t1 >= t0"));
    Assert(heart_period > 0 && action_potential_duration >= 0 &&
             action_potential_duration <= heart_period,
           ExcMessage("electrical_command: invalid activation, see "
                      "check_activation()"));

    // Fraction of [t0, t1] with u = +katp; u = -krs on the rest.
    double depolarized_fraction;
    if (t1 > t0)
      {
        const double d = depolarized_time(t1,
                                          depolarization_time,
                                          action_potential_duration,
                                          heart_period) -
                         depolarized_time(t0,
                                          depolarization_time,
                                          action_potential_duration,
                                          heart_period);
        depolarized_fraction = std::min(std::max(d / (t1 - t0), 0.), 1.);
      }
    else
      depolarized_fraction = is_depolarized(t0,
                                            depolarization_time,
                                            action_potential_duration,
                                            heart_period) ?
                               1. :
                               0.;

    // Mean |u| and mean |u|_+, (E1) of doc/bcs_time_discretisation.md.
    return {depolarized_fraction * katp + (1. - depolarized_fraction) * krs,
            depolarized_fraction * katp};
  }



  ElectricalCommand
  electrical_command(const double         t0,
                     const double         t1,
                     const BCSActivation &activation,
                     const double         katp,
                     const double         krs)
  {
    return electrical_command(t0,
                              t1,
                              activation.depolarization_time,
                              activation.action_potential_duration,
                              activation.heart_period,
                              katp,
                              krs);
  }
} // namespace sarcomere
