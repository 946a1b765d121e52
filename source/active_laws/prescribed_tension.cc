// A prescribed active tension sigma1D = Ta(x, t), dsigma1D/de1D = 0
// (eq. 3.1; Land et al. 2015, Problem 3).
#include <deal.II/base/function_parser.h>

#include <sarcomere/active_laws/active_law.h>
#include <sarcomere/utilities/input.h>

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
        tension =
          make_function_parser<3>(prm.get("Tension"), 1, "x,y,z,t", "Tension");
        tension_at_time =
          make_function_parser<3>(prm.get("Tension"), 1, "x,y,z,t", "Tension");
      }

      void
      check_inputs(const std::vector<Point<3>> &points,
                   const std::vector<double>   &times) const override
      {
        check_finite(*tension,
                     points,
                     times,
                     "Active law/prescribed tension/Tension");
      }

      // The parser's time is set here, once per step, and never during the
      // parallel assembly.
      void
      set_step(const double, const double t_new) override
      {
        tension->set_time(t_new);
      }

      bool
      prescribes_tension() const override
      {
        return true;
      }

      // A parser of its own: the assembly's parser keeps the step's time.
      double
      prescribed_tension(const ActivePoint &point,
                         const double       t) const override
      {
        tension_at_time->set_time(t);
        return tension_at_time->value(point.position);
      }

      ActiveStress
      stress(const ActivePoint &point,
             const std::vector<double> &,
             const double,
             std::vector<double> *) const override
      {
        return {tension->value(point.position), 0.};
      }

    private:
      std::unique_ptr<FunctionParser<3>> tension;
      std::unique_ptr<FunctionParser<3>> tension_at_time;
    };
  } // namespace
} // namespace sarcomere

SARCOMERE_REGISTER_ACTIVE_LAW(sarcomere::PrescribedTension,
                              "prescribed tension",
                              "sigma1D = Ta(x, y, z, t).")
