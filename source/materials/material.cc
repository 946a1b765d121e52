#include <sarcomere/materials/material.h>
#include <sarcomere/utilities/input.h>

namespace sarcomere
{
  namespace
  {
    const NamedChoice<Incompressibility> incompressibility_choice(
      {{"none", Incompressibility::none},
       {"penalty", Incompressibility::penalty},
       {"mixed penalty", Incompressibility::mixed_penalty},
       {"exact", Incompressibility::exact}});
  } // namespace

  void
  Material::declare_parameters(ParameterHandler &prm)
  {
    const auto &laws = PluginRegistry<PassiveLaw>::instance();
    prm.enter_subsection("Materials");
    {
      prm.declare_entry("Passive law",
                        "neo-Hooke",
                        Patterns::Selection(laws.pattern("neo-Hooke")),
                        "Passive strain energy; its parameters are in the "
                        "subsection of the same name." +
                          laws.descriptions());
      prm.declare_entry("Incompressibility",
                        "none",
                        Patterns::Selection(incompressibility_choice.pattern()),
                        "none: the passive law alone (compressible laws "
                        "only); penalty: add U(J) = kappa/4 (J^2 - 1 - 2 ln "
                        "J) at every quadrature point; mixed penalty: the "
                        "same U through a pressure field p = U'(J) "
                        "(Taylor-Hood, needs polynomial degree >= 2), which "
                        "does not lock when kappa is large against the "
                        "shear stiffness; exact: J = 1 by a pressure field "
                        "(Taylor-Hood, needs polynomial degree >= 2).");
      prm.declare_entry("Bulk modulus",
                        "1000",
                        Patterns::Double(0.,
                                         Patterns::Double::max_double_value),
                        "Penalty kappa of U(J) [stress unit]; used with "
                        "Incompressibility = penalty and mixed penalty.");
      prm.declare_entry("Density",
                        "0",
                        Patterns::Double(0.,
                                         Patterns::Double::max_double_value),
                        "Mass density rho in the reference configuration: "
                        "the inertia rho u'' of the dynamic schemes of Time "
                        "integration/Scheme, which need it > 0 [mass/length "
                        "unit^3].");
      prm.declare_entry("Viscosity",
                        "0",
                        Patterns::Double(0.,
                                         Patterns::Double::max_double_value),
                        "eta of the viscous pseudo-potential W_v = eta/2 "
                        "tr(E'^2): the stress S_v = eta E' with E' the rate "
                        "of the Green strain (doc/elastodynamics.md) [stress "
                        "unit x time unit].");
      laws.declare_parameters(prm);
    }
    prm.leave_subsection();
  }

  void
  Material::parse_parameters(ParameterHandler &prm)
  {
    prm.enter_subsection("Materials");
    law_name          = prm.get("Passive law");
    incompressibility = incompressibility_choice(prm.get("Incompressibility"),
                                                 "Materials/Incompressibility");
    bulk_modulus      = prm.get_double("Bulk modulus");
    density           = prm.get_double("Density");
    viscosity         = prm.get_double("Viscosity");
    try
      {
        law = PluginRegistry<PassiveLaw>::instance().create(law_name, prm);
      }
    catch (const std::exception &exc)
      {
        prm.leave_subsection();
        AssertThrow(false,
                    ExcMessage("Materials/" + law_name + ": " +
                               error_message(exc)));
      }
    prm.leave_subsection();

    AssertThrow(law->is_compressible() ||
                  incompressibility != Incompressibility::none,
                ExcMessage("Materials/Incompressibility = none is not "
                           "allowed with the " +
                           law_name +
                           " law, which has no volumetric stiffness: "
                           "choose penalty or exact."));
    AssertThrow(!law->has_closed_form() ||
                  incompressibility == Incompressibility::none,
                ExcMessage("Materials/" + law_name +
                           "/Tangent = hand-coded needs Materials/"
                           "Incompressibility = none."));
    AssertThrow((incompressibility != Incompressibility::penalty &&
                 incompressibility != Incompressibility::mixed_penalty) ||
                  bulk_modulus > 0,
                ExcMessage("Materials/Bulk modulus must be > 0 with "
                           "Incompressibility = penalty or mixed penalty."));
  }
} // namespace sarcomere
