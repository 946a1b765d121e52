#include <sarcomere/couplings/coupling.h>
#include <sarcomere/utilities/input.h>

namespace sarcomere
{
  void
  declare_coupling_parameters(ParameterHandler &prm)
  {
    const auto &couplings = PluginRegistry<Coupling>::instance();
    prm.enter_subsection("Circulation");
    prm.declare_entry(
      "Model",
      "none",
      Patterns::Selection("none|" + couplings.pattern()),
      "What ties the pressures of the cavities (Cavities/Boundary ids) to "
      "their volumes; each pressure is then an unknown of every step. none: "
      "no coupling (the cavity volumes are only measured). The parameters of "
      "each model are in the subsection of the same name." +
        couplings.descriptions());
    couplings.declare_parameters(prm);
    prm.leave_subsection();
  }

  std::unique_ptr<Coupling>
  create_coupling(ParameterHandler &prm, std::string &name)
  {
    prm.enter_subsection("Circulation");
    name = prm.get("Model");
    std::unique_ptr<Coupling> coupling;
    try
      {
        if (name != "none")
          coupling = PluginRegistry<Coupling>::instance().create(name, prm);
      }
    catch (const std::exception &exc)
      {
        prm.leave_subsection();
        AssertThrow(false,
                    ExcMessage("Circulation/" + name + ": " +
                               error_message(exc)));
      }
    prm.leave_subsection();
    return coupling;
  }
} // namespace sarcomere
