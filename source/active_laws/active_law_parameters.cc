#include <sarcomere/active_laws/active_law_parameters.h>

namespace sarcomere
{
  void
  ActiveLawParameters::declare_parameters(ParameterHandler &prm)
  {
    prm.enter_subsection("Active law");
    {
      prm.declare_entry("Type",
                        "none",
                        Patterns::Selection("none|prescribed tension"),
                        "Active fibre stress S_a = sigma f0 (x) f0: none, or "
                        "a prescribed tension sigma = Ta(x, y, z, t).");
      prm.declare_entry("Tension",
                        "0",
                        Patterns::Anything(),
                        "Ta(x, y, z, t) for Type = prescribed tension [stress "
                        "unit].");
    }
    prm.leave_subsection();
  }

  void
  ActiveLawParameters::parse_parameters(ParameterHandler &prm)
  {
    prm.enter_subsection("Active law");
    type = prm.get("Type") == "none" ? ActiveLawType::none :
                                       ActiveLawType::prescribed_tension;
    tension = prm.get("Tension");
    prm.leave_subsection();
  }
} // namespace sarcomere
