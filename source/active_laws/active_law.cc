#include <sarcomere/active_laws/active_law.h>
#include <sarcomere/utilities/input.h>

namespace sarcomere
{
  void
  declare_active_law_parameters(ParameterHandler &prm)
  {
    const auto &laws = PluginRegistry<ActiveLaw>::instance();
    prm.enter_subsection("Active law");
    prm.declare_entry("Type",
                      "none",
                      Patterns::Selection(laws.pattern("none")),
                      "Active fibre stress S_a = sigma1D f0 (x) f0; the "
                      "parameters of each law are in the subsection of the "
                      "same name." +
                        laws.descriptions());
    laws.declare_parameters(prm);
    prm.leave_subsection();
  }

  std::unique_ptr<ActiveLaw>
  create_active_law(ParameterHandler &prm, std::string &name)
  {
    prm.enter_subsection("Active law");
    name = prm.get("Type");
    std::unique_ptr<ActiveLaw> law;
    try
      {
        law = PluginRegistry<ActiveLaw>::instance().create(name, prm);
      }
    catch (const std::exception &exc)
      {
        prm.leave_subsection();
        AssertThrow(false,
                    ExcMessage("Active law/" + name + ": " +
                               error_message(exc)));
      }
    prm.leave_subsection();
    return law;
  }
} // namespace sarcomere
