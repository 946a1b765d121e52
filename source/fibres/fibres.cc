#include <deal.II/base/exceptions.h>

#include <sarcomere/fibres/fibres.h>
#include <sarcomere/scene.h>

#include <sstream>

namespace sarcomere
{
  void
  FibreParameters::declare_parameters(ParameterHandler &prm)
  {
    prm.enter_subsection("Fibres");
    {
      prm.declare_entry("Direction",
                        "1; 0; 0",
                        Patterns::Anything(),
                        "Fibre direction f0(x, y, z) in the reference "
                        "configuration, three expressions separated by ';'; "
                        "normalised at every point [-].");
    }
    prm.leave_subsection();
  }

  void
  FibreParameters::parse_parameters(ParameterHandler &prm)
  {
    prm.enter_subsection("Fibres");
    direction = prm.get("Direction");
    prm.leave_subsection();
  }

  FibreField::FibreField(const FibreParameters &parameters)
    : expression(
        make_function_parser<3>(parameters.direction, 3, "x,y,z", "Fibres/Direction"))
  {}

  Tensor<1, 3>
  FibreField::direction(const Point<3> &x) const
  {
    Tensor<1, 3> f;
    for (unsigned int d = 0; d < 3; ++d)
      f[d] = expression->value(x, d);
    const double norm = f.norm();
    if (!(norm > 1e-12))
      {
        std::ostringstream where;
        where << x;
        AssertThrow(false,
                    ExcMessage("Fibres/Direction has zero length at the point (" +
                               where.str() + ")."));
      }
    return f / norm;
  }
} // namespace sarcomere
