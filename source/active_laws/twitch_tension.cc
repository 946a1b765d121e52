// A prescribed twitch of active tension, started at each point by the
// electrical activation (doc/extending.md, the worked example):
//   sigma1D(t) = T_max s(t - Td),   dsigma1D/de1D = 0,
//   s(tau) = (tau / tau_peak) exp(1 - tau / tau_peak) for tau >= 0, else 0,
// with Td the depolarization time of the Activation subsection at the
// quadrature point. s rises from 0 at tau = 0 to its maximum 1 at
// tau = tau_peak and decays exponentially after it; it is continuous, with a
// kink at tau = 0. One twitch per run: APD and the heart period are not used.
#include <sarcomere/active_laws/active_law.h>

#include <cmath>

namespace sarcomere
{
  namespace
  {
    class TwitchTension : public ActiveLaw
    {
    public:
      static void
      declare_parameters(ParameterHandler &prm)
      {
        prm.declare_entry("Peak tension",
                          "1",
                          Patterns::Double(0.,
                                           Patterns::Double::max_double_value),
                          "T_max, the largest sigma1D, reached at Td + Time to "
                          "peak [stress unit].");
        prm.declare_entry("Time to peak",
                          "0.1",
                          Patterns::Double(0.,
                                           Patterns::Double::max_double_value),
                          "tau_peak > 0, from depolarization to the peak "
                          "[time unit].");
      }

      void
      parse_parameters(ParameterHandler &prm) override
      {
        peak_tension = prm.get_double("Peak tension");
        time_to_peak = prm.get_double("Time to peak");
        AssertThrow(time_to_peak > 0, ExcMessage("Time to peak must be > 0."));
      }

      // Td of every quadrature point is needed.
      bool
      uses_activation() const override
      {
        return true;
      }

      bool
      prescribes_tension() const override
      {
        return true;
      }

      double
      prescribed_tension(const ActivePoint &point,
                         const double       t) const override
      {
        const double tau = (t - point.depolarization_time) / time_to_peak;
        return tau <= 0 ? 0. : peak_tension * tau * std::exp(1. - tau);
      }

      // No state and no dependence on the strain: sigma1D is a function of
      // the time since depolarisation only.
      // The stress is evaluated at the end of the step.
      ActiveStress
      stress(const ActivePoint &point,
             const std::vector<double> &,
             const double,
             const StepInfo &step,
             std::vector<double> *) const override
      {
        return {prescribed_tension(point, step.t_new), 0.};
      }

    private:
      double peak_tension = 1;
      double time_to_peak = 0.1;
    };
  } // namespace
} // namespace sarcomere

SARCOMERE_REGISTER_ACTIVE_LAW(
  sarcomere::TwitchTension,
  "twitch tension",
  "sigma1D = T_max s(t - Td), s(tau) = tau/tau_peak "
  "exp(1 - tau/tau_peak) after depolarization, 0 "
  "before.")
