#include <sarcomere/materials/passive_laws.h>

namespace sarcomere
{
  void
  MaterialParameters::declare_parameters(ParameterHandler &prm)
  {
    prm.enter_subsection("Materials");
    {
      prm.declare_entry("Passive law",
                        "neo-Hooke",
                        Patterns::Selection("neo-Hooke|Guccione"),
                        "Passive strain energy: compressible neo-Hooke "
                        "W = mu/2 (tr C - 3 - 2 ln J) + lambda/2 (ln J)^2, or "
                        "Guccione W = C/2 (exp Q - 1) in the fibre frame.");
      prm.declare_entry("Incompressibility",
                        "none",
                        Patterns::Selection("none|penalty|exact"),
                        "none: the passive law alone (neo-Hooke only); "
                        "penalty: add U(J) = kappa/4 (J^2 - 1 - 2 ln J); "
                        "exact: J = 1 by a pressure field (Taylor-Hood, "
                        "needs polynomial degree >= 2).");
      prm.declare_entry("Tangent",
                        "automatic differentiation",
                        Patterns::Selection(
                          "automatic differentiation|hand-coded"),
                        "How stress and tangent are computed: Sacado AD of "
                        "the energy, or the hand-coded neo-Hooke formulas "
                        "(reference; neo-Hooke with Incompressibility = "
                        "none only).");
      prm.declare_entry("Shear modulus",
                        "1",
                        Patterns::Double(0., Patterns::Double::max_double_value),
                        "neo-Hooke mu [stress unit of the scene, e.g. kPa].");
      prm.declare_entry("Lame lambda",
                        "10",
                        Patterns::Double(0., Patterns::Double::max_double_value),
                        "neo-Hooke lambda [stress unit].");
      prm.declare_entry("Bulk modulus",
                        "1000",
                        Patterns::Double(0., Patterns::Double::max_double_value),
                        "Penalty kappa of U(J) [stress unit]; used with "
                        "Incompressibility = penalty.");
      prm.declare_entry("Guccione C",
                        "2",
                        Patterns::Double(0., Patterns::Double::max_double_value),
                        "Guccione C [stress unit].");
      prm.declare_entry("Guccione bf",
                        "8",
                        Patterns::Double(0., Patterns::Double::max_double_value),
                        "Guccione fibre exponent b_f [-].");
      prm.declare_entry("Guccione bt",
                        "2",
                        Patterns::Double(0., Patterns::Double::max_double_value),
                        "Guccione transverse exponent b_t [-].");
      prm.declare_entry("Guccione bfs",
                        "4",
                        Patterns::Double(0., Patterns::Double::max_double_value),
                        "Guccione fibre-shear exponent b_fs [-].");
    }
    prm.leave_subsection();
  }

  void
  MaterialParameters::parse_parameters(ParameterHandler &prm)
  {
    prm.enter_subsection("Materials");
    {
      law = prm.get("Passive law") == "neo-Hooke" ? PassiveLaw::neo_hooke :
                                                    PassiveLaw::guccione;
      const std::string inc = prm.get("Incompressibility");
      incompressibility     = inc == "none"    ? Incompressibility::none :
                              inc == "penalty" ? Incompressibility::penalty :
                                                 Incompressibility::exact;
      hand_coded_tangent = prm.get("Tangent") == "hand-coded";
      shear_modulus      = prm.get_double("Shear modulus");
      lame_lambda        = prm.get_double("Lame lambda");
      bulk_modulus       = prm.get_double("Bulk modulus");
      guccione_C         = prm.get_double("Guccione C");
      guccione_bf        = prm.get_double("Guccione bf");
      guccione_bt        = prm.get_double("Guccione bt");
      guccione_bfs       = prm.get_double("Guccione bfs");
    }
    prm.leave_subsection();

    AssertThrow(!(law == PassiveLaw::guccione &&
                  incompressibility == Incompressibility::none),
                ExcMessage("Materials/Incompressibility = none is not "
                           "allowed with the Guccione law, which has no "
                           "volumetric stiffness: choose penalty or exact."));
    AssertThrow(!hand_coded_tangent ||
                  (law == PassiveLaw::neo_hooke &&
                   incompressibility == Incompressibility::none),
                ExcMessage("Materials/Tangent = hand-coded exists only for "
                           "Passive law = neo-Hooke with Incompressibility = "
                           "none."));
    AssertThrow(law != PassiveLaw::neo_hooke || shear_modulus > 0,
                ExcMessage("Materials/Shear modulus must be > 0."));
    AssertThrow(law != PassiveLaw::guccione || guccione_C > 0,
                ExcMessage("Materials/Guccione C must be > 0."));
    AssertThrow(incompressibility != Incompressibility::penalty ||
                  bulk_modulus > 0,
                ExcMessage("Materials/Bulk modulus must be > 0 with "
                           "Incompressibility = penalty."));
  }
} // namespace sarcomere
