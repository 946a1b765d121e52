// A prescribed active tension sigma1D = Ta(x, t), dsigma1D/de1D = 0
// (eq. 3.1; Land et al. 2015, Problem 3).
#include <deal.II/base/function_parser.h>

#include <sarcomere/active_laws/active_law.h>
#include <sarcomere/utilities/input.h>
#include <sarcomere/utilities/space_time_function.h>

namespace sarcomere
{
  namespace
  {
    class PrescribedTension : public ActiveLaw
    {
    public:
      static void
      declare_parameters(ParameterHandler &prm)
      {
        prm.declare_entry("Tension",
                          "0",
                          Patterns::Anything(),
                          "Ta(x, y, z, t) [stress unit].");
      }

      void
      parse_parameters(ParameterHandler &prm) override
      {
        expression = prm.get("Tension");
        tension = std::make_unique<SpaceTimeFunction>(expression, 1, "Tension");
      }

      void
      check_inputs(const std::vector<Point<3>> &points,
                   const std::vector<double>   &times) const override
      {
        check_finite(
          *make_function_parser<3>(expression, 1, "x,y,z,t", "Tension"),
          points,
          times,
          "Active law/prescribed tension/Tension");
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
        return tension->value(point.position, t);
      }

      ActiveStress
      stress(const ActivePoint &point,
             const std::vector<double> &,
             const double,
             const StepInfo &step,
             std::vector<double> *) const override
      {
        return {tension->value(point.position, step.t_new), 0.};
      }

    private:
      std::string                        expression;
      std::unique_ptr<SpaceTimeFunction> tension;
    };
  } // namespace
} // namespace sarcomere

SARCOMERE_REGISTER_ACTIVE_LAW(sarcomere::PrescribedTension,
                              "prescribed tension",
                              "sigma1D = Ta(x, y, z, t).")
