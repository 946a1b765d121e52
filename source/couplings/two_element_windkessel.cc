// The coupling `two-element windkessel`, the worked example of
// doc/extending.md: each cavity ejects into (and refills from) a
// compliance C parallel to a resistance R that drains to p_ven, with no
// valves,
//   C dp/dt = Q - (p - p_ven) / R,   Q = -dV/dt,
// by backward Euler over the step from (V_n, p_n):
//   r = p - (C p_n - (V - V_n) + dt p_ven / R) / (C + dt / R) = 0.
#include <sarcomere/couplings/coupling.h>

namespace sarcomere
{
  namespace
  {
    class TwoElementWindkessel : public CopyableCoupling<TwoElementWindkessel>
    {
    public:
      static void
      declare_parameters(ParameterHandler &prm)
      {
        const double max = Patterns::Double::max_double_value;
        prm.declare_entry("Resistance",
                          "1.2e8",
                          Patterns::Double(0, max),
                          "R > 0 [Pa s/m^3] (default 0.9 mmHg s/mL).");
        prm.declare_entry("Compliance",
                          "8.6e-9",
                          Patterns::Double(0, max),
                          "C > 0 [m^3/Pa] (default 1.15 mL/mmHg).");
        prm.declare_entry("Venous pressure",
                          "0",
                          Patterns::Double(-max, max),
                          "p_ven, where R drains to [Pa].");
        prm.declare_entry("Initial pressure",
                          "0",
                          Patterns::Double(-max, max),
                          "p of every cavity at t = 0 [Pa].");
      }

      void
      parse_parameters(ParameterHandler &prm) override
      {
        R                = prm.get_double("Resistance");
        C                = prm.get_double("Compliance");
        p_ven            = prm.get_double("Venous pressure");
        initial_pressure = prm.get_double("Initial pressure");
        AssertThrow(R > 0, ExcMessage("Resistance must be > 0."));
        AssertThrow(C > 0, ExcMessage("Compliance must be > 0."));
      }

      void
      check_inputs(const std::vector<std::string> &cavities,
                   const std::vector<double> &) const override
      {
        AssertThrow(!cavities.empty(),
                    ExcMessage("Circulation/Model = two-element windkessel "
                               "needs a cavity (Cavities/Boundary ids)."));
      }

      void
      initialize(const CouplingSetup &setup) override
      {
        V = setup.reference_volumes;
        p.assign(V.size(), initial_pressure);
        p_previous = p;
      }

      void
      start_step(const StepInfo &step) override
      {
        dt = step.dt();
      }

      CouplingEquations
      equations(const std::vector<double> &volumes,
                const std::vector<double> &pressures) const override
      {
        CouplingEquations e(V.size());
        const double      a = 1. / (C + dt / R);
        for (unsigned int k = 0; k < V.size(); ++k)
          {
            e.residual(k) = pressures[k] - a * (C * p[k] - (volumes[k] - V[k]) +
                                                dt * p_ven / R);
            e.d_volume(k, k)   = a;
            e.d_pressure(k, k) = 1;
          }
        return e;
      }

      std::vector<double>
      pressure_guess(const double extrapolation) const override
      {
        std::vector<double> guess = p;
        for (unsigned int k = 0; k < p.size(); ++k)
          guess[k] += extrapolation * (p[k] - p_previous[k]);
        return guess;
      }

      void
      commit(const std::vector<double> &volumes,
             const std::vector<double> &pressures) override
      {
        V          = volumes;
        p_previous = p;
        p          = pressures;
      }

      void
      save(StateMap &state) const override
      {
        state["two-element windkessel/volumes"]            = V;
        state["two-element windkessel/pressures"]          = p;
        state["two-element windkessel/previous pressures"] = p_previous;
      }

      void
      load(const StateMap &state) override
      {
        const std::size_t k = V.size();
        V = state_entry(state, "two-element windkessel/volumes", k);
        p = state_entry(state, "two-element windkessel/pressures", k);
        p_previous =
          state_entry(state, "two-element windkessel/previous pressures", k);
      }

    private:
      double              R = 1, C = 1, p_ven = 0, initial_pressure = 0;
      double              dt = 0;
      std::vector<double> V, p, p_previous; // accepted, per cavity
    };
  } // namespace
} // namespace sarcomere

SARCOMERE_REGISTER_COUPLING(sarcomere::TwoElementWindkessel,
                            "two-element windkessel",
                            "each cavity ejects into and refills from a "
                            "compliance parallel to a resistance (no valves; "
                            "the worked example of doc/extending.md).")
