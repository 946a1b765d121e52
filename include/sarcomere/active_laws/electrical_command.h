// Electrical command u(t) of the Bestel-Clement-Sorine law, (C1) of
// doc/bcs_time_discretisation.md §1, and its exact averages over a time step,
// (E1) of §2.
#ifndef sarcomere_active_laws_electrical_command_h
#define sarcomere_active_laws_electrical_command_h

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
} // namespace sarcomere

#endif
