// The coupling `prescribed pressure`: p_k = P_k(t) for each cavity, in the
// order of Cavities/Boundary ids. Unlike a follower pressure on boundary ids
// (Boundary conditions/Pressure), the load is -p dV/du of the closed cavity,
// so the closing plane's pressure reaches the base ring and the pressure's
// work is -p dV (eq. 4.6).
#include <deal.II/base/function_parser.h>
#include <deal.II/base/utilities.h>

#include <sarcomere/couplings/coupling.h>
#include <sarcomere/utilities/input.h>
#include <sarcomere/utilities/space_time_function.h>

namespace sarcomere
{
  namespace
  {
    class PrescribedPressure : public CopyableCoupling<PrescribedPressure>
    {
    public:
      static void
      declare_parameters(ParameterHandler &prm)
      {
        prm.declare_entry("Pressure",
                          "0",
                          Patterns::Anything(),
                          "P_k(t), one expression of t per cavity, separated "
                          "by ';' [stress unit].");
      }

      void
      parse_parameters(ParameterHandler &prm) override
      {
        expression = prm.get("Pressure");
        n          = Utilities::split_string_list(expression, ';').size();
        pressure =
          std::make_shared<SpaceTimeFunction>(expression, n, "Pressure");
      }

      void
      check_inputs(const std::vector<std::string> &cavities,
                   const std::vector<double>      &times) const override
      {
        AssertThrow(!cavities.empty() && cavities.size() == n,
                    ExcMessage("Circulation/prescribed pressure/Pressure has " +
                               std::to_string(n) +
                               " expression(s), one per cavity; "
                               "Cavities/Boundary ids names " +
                               std::to_string(cavities.size()) + "."));
        check_finite(*make_function_parser<3>(expression, n, "x,y,z,t", ""),
                     {Point<3>()},
                     times,
                     "Circulation/prescribed pressure/Pressure");
      }

      void
      initialize(const CouplingSetup &) override
      {
        start_step({0., 0.});
        p = target;
      }

      void
      start_step(const StepInfo &step) override
      {
        target.resize(n);
        for (unsigned int k = 0; k < n; ++k)
          target[k] = pressure->value(Point<3>(), step.t_new, k);
      }

      CouplingEquations
      equations(const std::vector<double> &,
                const std::vector<double> &pressures) const override
      {
        CouplingEquations e(n);
        for (unsigned int k = 0; k < n; ++k)
          {
            e.residual(k)      = pressures[k] - target[k];
            e.d_pressure(k, k) = 1;
          }
        return e;
      }

      std::vector<double>
      pressure_guess(const double) const override
      {
        return target;
      }

      void
      commit(const std::vector<double> &,
             const std::vector<double> &pressures) override
      {
        p = pressures;
      }

      void
      save(StateMap &state) const override
      {
        state["prescribed pressure"] = p;
      }

      void
      load(const StateMap &state) override
      {
        p = state_entry(state, "prescribed pressure", n);
      }

    private:
      std::string                        expression;
      unsigned int                       n = 1;
      std::shared_ptr<SpaceTimeFunction> pressure;
      std::vector<double>                target, p;
    };
  } // namespace
} // namespace sarcomere

SARCOMERE_REGISTER_COUPLING(sarcomere::PrescribedPressure,
                            "prescribed pressure",
                            "p_k = P_k(t), given per cavity.")
