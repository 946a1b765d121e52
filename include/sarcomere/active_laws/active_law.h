// The active-law family (doc/equations.md, section 3): the active fibre
// stress S_a = sigma1D f0 (x) f0 at a quadrature point, chosen by
// `Active law/Type`. A law is one source file: a class derived from
// ActiveLaw, its parameters in its own subsection, and one
// SARCOMERE_REGISTER_ACTIVE_LAW line (doc/extending.md).
#ifndef sarcomere_active_laws_active_law_h
#define sarcomere_active_laws_active_law_h

#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/point.h>

#include <sarcomere/base/plugin_registry.h>
#include <sarcomere/solver/step_info.h>

#include <memory>
#include <string>
#include <vector>

namespace sarcomere
{
  using namespace dealii;

  // What an active law knows of its quadrature point, fixed for the run: the
  // reference position and the electrical activation interpolated there
  // (Activation subsection; only for laws that use it).
  struct ActivePoint
  {
    Point<3> position;
    double   depolarization_time       = 0; // Td
    double   action_potential_duration = 0; // APD
    double   heart_period              = 0; // hp
  };

  // sigma1D and its consistent derivative d sigma1D / d e1D.
  struct ActiveStress
  {
    double stress          = 0;
    double dstress_dstrain = 0;
  };

  class ActiveLaw
  {
  public:
    virtual ~ActiveLaw() = default;

    // Reads the law's own subsection (the registry enters it).
    virtual void
    parse_parameters(ParameterHandler &prm) = 0;

    // Whether sigma1D depends on the Activation subsection (Td, APD, hp).
    virtual bool
    uses_activation() const
    {
      return false;
    }

    // Names of the state variables at a quadrature point (also the names
    // of their cell averages in the output); their number is the state's
    // size.
    virtual std::vector<std::string>
    state_names() const
    {
      return {};
    }

    // How many of the state variables, from the first, are written to the
    // output.
    virtual unsigned int
    n_output_states() const
    {
      return state_names().size();
    }

    // The state at t = 0 at `point`.
    virtual void
    initialize(const ActivePoint &point, std::vector<double> &state) const
    {
      (void)point;
      (void)state;
    }

    // Checks the law's expressions before anything is written: that they
    // are finite at `points` (the mesh vertices) and `times` (samples up to
    // the end time); an error names the entry.
    virtual void
    check_inputs(const std::vector<Point<3>> &points,
                 const std::vector<double>   &times) const
    {
      (void)points;
      (void)times;
    }

    // Whether sigma1D is a prescribed function of the point and the time
    // (not of the strain or a state), and its value at `point` and time t:
    // the statistics column prescribed_tension. Called on one thread.
    virtual bool
    prescribes_tension() const
    {
      return false;
    }
    virtual double
    prescribed_tension(const ActivePoint &point, const double t) const
    {
      (void)point;
      (void)t;
      return 0;
    }

    // sigma1D at step.t_new for the trial fibre strain e1D, from the
    // committed state `state` at step.t_old; the trial state goes into
    // `trial` if it is not null. Pure and thread-safe: called at every
    // Newton iterate. A law keeps no clock: the step is an argument.
    virtual ActiveStress
    stress(const ActivePoint         &point,
           const std::vector<double> &state,
           const double               fibre_strain,
           const StepInfo            &step,
           std::vector<double>       *trial) const = 0;
  };

  // The `Active law` subsection: the choice of law and each law's own
  // subsection.
  void
  declare_active_law_parameters(ParameterHandler &prm);

  // The law named by `Active law/Type`, with its parameters.
  std::unique_ptr<ActiveLaw>
  create_active_law(ParameterHandler &prm, std::string &name);
} // namespace sarcomere

#define SARCOMERE_REGISTER_ACTIVE_LAW(Class, name, description) \
  SARCOMERE_REGISTER_PLUGIN(::sarcomere::ActiveLaw, Class, name, description)

#endif
