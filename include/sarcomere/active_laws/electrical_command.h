// Electrical command u(t) of the Bestel-Clement-Sorine law: the piecewise
// constant (C1) of doc/bcs_time_discretisation.md §1, or the smooth a(t) of
// the 2025 cardiac elastodynamics benchmark, (L1) of doc/benchmark_loads.md;
// its exact averages over a time step, (E1) of §2, and the pieces of a step
// on which u keeps its sign.
#ifndef sarcomere_active_laws_electrical_command_h
#define sarcomere_active_laws_electrical_command_h

#include <sarcomere/utilities/sigmoid_pulse.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

namespace sarcomere
{
  /**
   * The activation of one quadrature point: the command (C1) switches to
   * u = +katp at t = Td + k hp and back to u = -krs at t = Td + k hp + APD,
   * k = 0, 1, ... (u = -krs before Td). Td and APD vary in space.
   */
  struct BCSActivation
  {
    double depolarization_time;       // Td [time]
    double action_potential_duration; // APD, in [0, hp] [time]
    double heart_period;              // hp > 0 [time]
  };

  /**
   * The electrical command averaged over a time step [t0, t1]:
   * abs_u = (1/dt) \int |u| dt and pos_u = (1/dt) \int |u|_+ dt. u(t) is
   * piecewise constant, so both averages are exact (time fractions).
   */
  struct ElectricalCommand
  {
    double abs_u; // mean |u| over the step [1/time]
    double pos_u; // mean |u|_+ = max(u, 0) over the step [1/time]
  };

  /**
   * Throws ExcMessage naming the offending quantity unless Td is finite,
   * hp > 0 and 0 <= APD <= hp. Call it once per scene (or per nodal value),
   * not at every quadrature point.
   */
  void
  check_activation(const double depolarization_time,
                   const double action_potential_duration,
                   const double heart_period);

  /**
   * Whether the point is depolarised at time t ((C1) of
   * doc/bcs_time_discretisation.md):
   * t >= Td and ((t - Td) mod hp) < APD, i.e. u(t) = +katp.
   */
  bool
  is_depolarized(const double t,
                 const double depolarization_time,
                 const double action_potential_duration,
                 const double heart_period);

  /**
   * Exact averages of |u| and |u|_+ over [t0, t1] for the command (C1):
   *   u(t) = +katp  if t >= Td and ((t - Td) mod hp) < APD,
   *   u(t) = -krs   otherwise (in particular for t < Td: at rest).
   * Steps that straddle a depolarisation, a repolarisation or several beats
   * are handled by computing the depolarised time in [t0, t1]. For t1 == t0
   * the instantaneous values at t0 are returned. Requires t1 >= t0 and the
   * conditions of check_activation() (checked in debug mode only).
   */
  ElectricalCommand
  electrical_command(const double t0,
                     const double t1,
                     const double depolarization_time,
                     const double action_potential_duration,
                     const double heart_period,
                     const double katp,
                     const double krs);

  /**
   * The same with the activation of the point.
   */
  ElectricalCommand
  electrical_command(const double         t0,
                     const double         t1,
                     const BCSActivation &activation,
                     const double         katp,
                     const double         krs);

  /**
   * A piece of a time step on which u does not change sign: its length, the
   * means of |u| and |u|_+ over it (exact) and |u|, |u|_+ at its end. On a
   * piece of constant u all four are that constant's.
   */
  struct CommandSegment
  {
    double length;
    double abs_u, pos_u;         // means [1/time]
    double end_abs_u, end_pos_u; // at the end of the piece [1/time]
  };

  /**
   * The benchmark's smooth command (L1), the same at every point:
   *   a(t) = alpha_max f(t) + alpha_min (1 - f(t)),
   *   f(t) = S+(t - t_sys) S-(t - t_dias),  S+-(D) = (1 +- tanh(D/gamma))/2.
   * Its integral is known in closed form (L2), so the means of |a| and
   * |a|_+ over a piece between two sign changes of a are exact.
   */
  class SigmoidCommand
  {
  public:
    // Throws ExcMessage naming `entry` unless gamma > 0 and t_dias > t_sys,
    // all finite.
    SigmoidCommand(const double       alpha_max,
                   const double       alpha_min,
                   const double       t_sys,
                   const double       t_dias,
                   const double       gamma,
                   const std::string &entry);

    // a(t) [1/time].
    double
    value(const double t) const;

    // The piece [t0, t1] of one sign of a: the means from (L2).
    CommandSegment
    segment(const double t0, const double t1) const;

    // Calls f(segment) for the pieces of [t0, t1] between the sign changes
    // of a, in order; no allocation.
    template <typename F>
    void
    for_each_segment(const double t0, const double t1, F &&f) const
    {
      double t = t0;
      for (const double zero : zeros)
        if (zero > t && zero < t1)
          {
            f(segment(t, zero));
            t = zero;
          }
      f(segment(t, t1));
    }

  private:
    double              alpha_max, alpha_min;
    SigmoidPulse        pulse;
    std::vector<double> zeros; // the sign changes of a (at most two)
  };

  /**
   * The command over one step [t0, t1], as the BCS law walks it: the pieces
   * of constant u of (C1) for an activation (doc/bcs_time_discretisation.md
   * §2, exact), the pieces of one sign of the smooth command (L1), or one
   * piece with the averages (E1).
   */
  class StepCommand
  {
  public:
    StepCommand(const double         t0,
                const double         t1,
                const BCSActivation &activation,
                const double         katp,
                const double         krs)
      : t0(t0)
      , t1(t1)
      , activation(&activation)
      , smooth(nullptr)
      , average{0., 0.}
      , katp(katp)
      , krs(krs)
    {}

    StepCommand(const double t0, const double t1, const SigmoidCommand &command)
      : t0(t0)
      , t1(t1)
      , activation(nullptr)
      , smooth(&command)
      , average{0., 0.}
      , katp(0.)
      , krs(0.)
    {}

    StepCommand(const ElectricalCommand &command, const double dt)
      : t0(0.)
      , t1(dt)
      , activation(nullptr)
      , smooth(nullptr)
      , average(command)
      , katp(0.)
      , krs(0.)
    {}

    // Calls f(segment) for the pieces of [t0, t1] in order. The switch
    // times Td + k hp and Td + k hp + APD are computed from the beat index
    // k, so that neighbouring pieces share their end points; pieces of
    // zero length are skipped, so a switch that moves through t0 or t1
    // changes the pieces continuously. No allocation.
    template <typename F>
    void
    for_each_segment(F &&f) const
    {
      if (smooth != nullptr)
        {
          smooth->for_each_segment(t0, t1, f);
          return;
        }
      if (activation == nullptr)
        {
          f(CommandSegment{t1 - t0,
                           average.abs_u,
                           average.pos_u,
                           average.abs_u,
                           average.pos_u});
          return;
        }
      const double Td   = activation->depolarization_time;
      const double APD  = activation->action_potential_duration;
      const double hp   = activation->heart_period;
      double       t    = t0;
      const auto   emit = [&](const double end, const bool depolarized) {
        const double e = std::min(end, t1);
        if (e > t)
          {
            const double abs_u = depolarized ? katp : krs;
            const double pos_u = depolarized ? katp : 0.;
            f(CommandSegment{e - t, abs_u, pos_u, abs_u, pos_u});
            t = e;
          }
      };
      if (t < Td)
        emit(Td, false);
      if (t1 > Td)
        // Start one beat early: a floor() off by one ulp only produces
        // empty pieces.
        for (double k = std::max(std::floor((t - Td) / hp) - 1., 0.); t < t1;
             k += 1.)
          {
            emit(Td + k * hp + APD, true);
            emit(Td + (k + 1.) * hp, false);
          }
    }

    // No time with u > 0 in [t0, t1]: then kc and tau_c only decay.
    bool
    at_rest() const
    {
      if (activation)
        return !(t1 > activation->depolarization_time);
      return !(averages().pos_u > 0.);
    }

    // The averages (E1) over the step.
    ElectricalCommand
    averages() const
    {
      if (activation == nullptr && smooth == nullptr)
        return average;
      ElectricalCommand c{0., 0.};
      for_each_segment([&](const CommandSegment &segment) {
        c.abs_u += segment.length * segment.abs_u;
        c.pos_u += segment.length * segment.pos_u;
      });
      return {c.abs_u / (t1 - t0), c.pos_u / (t1 - t0)};
    }

  private:
    const double                t0, t1;
    const BCSActivation *const  activation;
    const SigmoidCommand *const smooth;
    const ElectricalCommand     average;
    const double                katp, krs;
  };
} // namespace sarcomere

#endif
