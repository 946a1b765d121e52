#include <sarcomere/active_laws/bcs_active_law.h>
#include <sarcomere/base/step_failure.h>
#include <sarcomere/utilities/input.h>

#include <cmath>
#include <sstream>

namespace sarcomere
{
  namespace
  {
    const NamedChoice<BCSTimeScheme>
      scheme_choice({{"backward Euler", BCSTimeScheme::backward_euler},
                     {"midpoint", BCSTimeScheme::midpoint}});
    const NamedChoice<bool> command_choice({{"piecewise constant", false},
                                            {"benchmark 2025", true}});
  } // namespace

  void
  BCSActiveLaw::declare_parameters(ParameterHandler &prm)
  {
    // Ranges are checked by BCSParameters::check() with messages that name
    // the entry; the patterns only demand numbers.
    const double max = Patterns::Double::max_double_value;
    prm.declare_entry("sigma0",
                      "1.25e5",
                      Patterns::Double(-max, max),
                      "Maximal active tension sigma0 [Pa].");
    prm.declare_entry("k0",
                      "1e5",
                      Patterns::Double(-max, max),
                      "Maximal active stiffness k0 [Pa].");
    prm.declare_entry("katp",
                      "35",
                      Patterns::Double(-max, max),
                      "Contraction (ATP binding) rate katp [1/s], > 0.");
    prm.declare_entry("krs",
                      "20",
                      Patterns::Double(-max, max),
                      "Relaxation rate krs [1/s], > 0.");
    prm.declare_entry("alpha",
                      "1.5",
                      Patterns::Double(-max, max),
                      "Cross-bridge destruction by fast length changes "
                      "alpha [-], >= 0.");
    prm.declare_entry("n0",
                      "1",
                      Patterns::Double(-max, max),
                      "Fraction of recruitable cross-bridges n0 [-], in "
                      "[0, 1].");
    prm.declare_entry("Es",
                      "3e6",
                      Patterns::Double(-max, max),
                      "Modulus of the series elastic element Es [Pa], > 0.");
    prm.declare_entry("mu",
                      "70",
                      Patterns::Double(-max, max),
                      "Viscosity of the contractile branch mu [Pa s], > 0 "
                      "(>= 0 with a rigid series element: mu = 0 gives "
                      "sigma1D = tau_c).");
    prm.declare_entry("Series element",
                      "true",
                      Patterns::Bool(),
                      "false: rigid series element, ec = e1D and "
                      "sigma1D = tau_c + mu de1D/dt (no local solve).");
    prm.declare_entry("Time scheme",
                      "midpoint",
                      Patterns::Selection(scheme_choice.pattern()),
                      "Implicit integration of the sarcomere ODEs "
                      "(doc/bcs_time_discretisation.md).");
    prm.declare_entry(
      "Electrical command",
      "piecewise constant",
      Patterns::Selection(command_choice.pattern()),
      "The command u(t): piecewise constant, +katp while depolarised and "
      "-krs otherwise, from the Activation subsection; or benchmark 2025, "
      "the smooth a(t) = alpha_max f + alpha_min (1 - f), f = S+(t - t_sys) "
      "S-(t - t_dias), of the 2025 cardiac elastodynamics benchmark, the "
      "same everywhere (subsection Benchmark 2025; katp, krs and the "
      "Activation subsection are then not used). doc/benchmark_loads.md.");
    prm.enter_subsection("Benchmark 2025");
    {
      prm.declare_entry("alpha_max",
                        "5",
                        Patterns::Double(-max, max),
                        "alpha_max, a(t) in systole (f = 1) [1/s].");
      prm.declare_entry("alpha_min",
                        "-30",
                        Patterns::Double(-max, max),
                        "alpha_min, a(t) in diastole (f = 0) [1/s].");
      prm.declare_entry("t_sys",
                        "0.16",
                        Patterns::Double(-max, max),
                        "Start of systole t_sys [s].");
      prm.declare_entry("t_dias",
                        "0.484",
                        Patterns::Double(-max, max),
                        "Start of diastole t_dias [s], > t_sys.");
      prm.declare_entry("gamma",
                        "0.005",
                        Patterns::Double(-max, max),
                        "Width gamma of the tanh steps [s], > 0.");
    }
    prm.leave_subsection();
    prm.declare_entry("Initial condition",
                      "0; 0",
                      Patterns::Anything(),
                      "The seed's ini_cond_v: kc [Pa]; tau_c [Pa] at t = "
                      "0, as expressions of x, y, z.");
  }

  void
  BCSActiveLaw::parse_parameters(ParameterHandler &prm)
  {
    BCSParameters p;
    p.sigma0         = prm.get_double("sigma0");
    p.k0             = prm.get_double("k0");
    p.katp           = prm.get_double("katp");
    p.krs            = prm.get_double("krs");
    p.alpha          = prm.get_double("alpha");
    p.n0             = prm.get_double("n0");
    p.Es             = prm.get_double("Es");
    p.mu             = prm.get_double("mu");
    p.series_element = prm.get_bool("Series element");
    const BCSTimeScheme scheme =
      scheme_choice(prm.get("Time scheme"), "Time scheme");
    try
      {
        p.check();
      }
    catch (const std::exception &exc)
      {
        std::string message = error_message(exc);
        if (message.rfind("BCS law: ", 0) == 0)
          message = message.substr(9);
        AssertThrow(false, ExcMessage(message));
      }
    law = std::make_unique<BCSLaw>(p, scheme);
    if (command_choice(prm.get("Electrical command"), "Electrical command"))
      {
        prm.enter_subsection("Benchmark 2025");
        const double alpha_max = prm.get_double("alpha_max");
        const double alpha_min = prm.get_double("alpha_min");
        const double t_sys     = prm.get_double("t_sys");
        const double t_dias    = prm.get_double("t_dias");
        const double gamma     = prm.get_double("gamma");
        prm.leave_subsection();
        smooth_command = std::make_unique<SigmoidCommand>(
          alpha_max, alpha_min, t_sys, t_dias, gamma, "Benchmark 2025");
      }
    initial_condition = make_function_parser<3>(prm.get("Initial condition"),
                                                2,
                                                "x,y,z",
                                                "Initial condition");
  }

  std::vector<std::string>
  BCSActiveLaw::state_names() const
  {
    return {"active_stiffness",
            "active_tension",
            "contractile_strain",
            "fibre_strain_n",
            "fibre_strain_n_minus_1",
            "time_step_n_minus_1"};
  }

  BCSState
  BCSActiveLaw::to_state(const std::vector<double> &state)
  {
    return BCSState{state[0], state[1], state[2], state[3], state[4], state[5]};
  }

  void
  BCSActiveLaw::from_state(const BCSState &s, std::vector<double> &state)
  {
    state = {s.stiffness,
             s.tension,
             s.contractile_strain,
             s.fibre_strain,
             s.previous_fibre_strain,
             s.previous_time_step};
  }

  void
  BCSActiveLaw::initialize(const ActivePoint   &point,
                           std::vector<double> &state) const
  {
    const double stiffness = initial_condition->value(point.position, 0);
    const double tension   = initial_condition->value(point.position, 1);
    if (!std::isfinite(stiffness) || !std::isfinite(tension))
      {
        std::ostringstream where;
        where << point.position;
        AssertThrow(false,
                    ExcMessage("Active law/BCS/Initial condition is not finite "
                               "at the quadrature point (" +
                               where.str() + ")."));
      }
    AssertThrow(stiffness >= 0,
                ExcMessage("Active law/BCS/Initial condition: the active "
                           "stiffness kc must be >= 0."));
    // The reference configuration, e1D = 0, with the Hill-Maxwell element
    // in equilibrium: ec = -tau_c/Es, sigma1D = tau_c.
    from_state(law->initial_state(stiffness, tension, 0.), state);
  }

  ActiveStress
  BCSActiveLaw::stress(const ActivePoint         &point,
                       const std::vector<double> &state,
                       const double               fibre_strain,
                       const StepInfo            &step,
                       std::vector<double>       *trial) const
  {
    // The law holds at all times, before the first depolarisation too
    // (u = -krs there); it is continuous in Td.
    BCSResponse response;
    try
      {
        response = smooth_command ?
                     law->update(to_state(state),
                                 fibre_strain,
                                 step.t_old,
                                 step.t_new,
                                 *smooth_command) :
                     law->update(to_state(state),
                                 fibre_strain,
                                 step.t_old,
                                 step.t_new,
                                 BCSActivation{point.depolarization_time,
                                               point.action_potential_duration,
                                               point.heart_period});
      }
    catch (const ExcBCSLocalSolveFailed &exc)
      {
        throw StepFailure(error_message(exc));
      }
    if (trial)
      from_state(response.state, *trial);
    return {response.stress, response.dstress_dstrain};
  }
} // namespace sarcomere

SARCOMERE_REGISTER_ACTIVE_LAW(sarcomere::BCSActiveLaw,
                              "BCS",
                              "the Bestel-Clement-Sorine sarcomere law, "
                              "driven by the Activation subsection (or by "
                              "the benchmark's a(t)).")
