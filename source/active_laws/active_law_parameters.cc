#include <sarcomere/active_laws/active_law_parameters.h>
#include <sarcomere/utilities/input.h>

namespace sarcomere
{
  void
  ActiveLawParameters::declare_parameters(ParameterHandler &prm)
  {
    prm.enter_subsection("Active law");
    {
      prm.declare_entry("Type",
                        "none",
                        Patterns::Selection("none|prescribed tension|BCS"),
                        "Active fibre stress S_a = sigma1D f0 (x) f0: none; a "
                        "prescribed tension sigma1D = Ta(x, y, z, t); or the "
                        "Bestel-Clement-Sorine sarcomere law driven by the "
                        "Activation subsection.");
      prm.declare_entry("Tension",
                        "0",
                        Patterns::Anything(),
                        "Ta(x, y, z, t) for Type = prescribed tension [stress "
                        "unit].");
      const double max = Patterns::Double::max_double_value;
      prm.enter_subsection("BCS");
      {
        // Ranges are checked by BCSParameters::check() with messages that
        // name the entry; the patterns only demand numbers.
        prm.declare_entry("sigma0", "1.25e5", Patterns::Double(-max, max),
                          "Maximal active tension sigma0 [Pa].");
        prm.declare_entry("k0", "1e5", Patterns::Double(-max, max),
                          "Maximal active stiffness k0 [Pa].");
        prm.declare_entry("katp", "35", Patterns::Double(-max, max),
                          "Contraction (ATP binding) rate katp [1/s], > 0.");
        prm.declare_entry("krs", "20", Patterns::Double(-max, max),
                          "Relaxation rate krs [1/s], > 0.");
        prm.declare_entry("alpha", "1.5", Patterns::Double(-max, max),
                          "Cross-bridge destruction by fast length changes "
                          "alpha [-], >= 0.");
        prm.declare_entry("n0", "1", Patterns::Double(-max, max),
                          "Fraction of recruitable cross-bridges n0 [-], in "
                          "[0, 1].");
        prm.declare_entry("Es", "3e6", Patterns::Double(-max, max),
                          "Modulus of the series elastic element Es [Pa], > 0.");
        prm.declare_entry("mu", "70", Patterns::Double(-max, max),
                          "Viscosity of the contractile branch mu [Pa s], > 0.");
        prm.declare_entry("Series element",
                          "true",
                          Patterns::Bool(),
                          "false: rigid series element, ec = e1D and "
                          "sigma1D = tau_c + mu de1D/dt (no local solve).");
        prm.declare_entry("Time scheme",
                          "midpoint",
                          Patterns::Selection("backward Euler|midpoint"),
                          "Implicit integration of the sarcomere ODEs: first "
                          "order backward Euler or the second-order mid-point "
                          "scheme (doc/bcs_time_discretisation.md).");
        prm.declare_entry("Initial condition",
                          "0; 0",
                          Patterns::Anything(),
                          "The seed's ini_cond_v: kc [Pa]; tau_c [Pa] at t = "
                          "0, as expressions of x, y, z; ec starts at 0.");
      }
      prm.leave_subsection();
    }
    prm.leave_subsection();
  }

  void
  ActiveLawParameters::parse_parameters(ParameterHandler &prm)
  {
    prm.enter_subsection("Active law");
    const std::string name = prm.get("Type");
    type = name == "none"                 ? ActiveLawType::none :
           name == "prescribed tension" ? ActiveLawType::prescribed_tension :
                                          ActiveLawType::bcs;
    tension = prm.get("Tension");
    prm.enter_subsection("BCS");
    bcs.sigma0         = prm.get_double("sigma0");
    bcs.k0             = prm.get_double("k0");
    bcs.katp           = prm.get_double("katp");
    bcs.krs            = prm.get_double("krs");
    bcs.alpha          = prm.get_double("alpha");
    bcs.n0             = prm.get_double("n0");
    bcs.Es             = prm.get_double("Es");
    bcs.mu             = prm.get_double("mu");
    bcs.series_element = prm.get_bool("Series element");
    scheme = prm.get("Time scheme") == "midpoint" ? BCSTimeScheme::midpoint :
                                                     BCSTimeScheme::backward_euler;
    initial_condition = prm.get("Initial condition");
    prm.leave_subsection();
    prm.leave_subsection();
    if (type == ActiveLawType::bcs)
      {
        try
          {
            bcs.check();
          }
        catch (const std::exception &exc)
          {
            std::string message = error_message(exc);
            if (message.rfind("BCS law: ", 0) == 0)
              message = message.substr(9);
            AssertThrow(false, ExcMessage("Active law/BCS: " + message));
          }
      }
  }
} // namespace sarcomere
