// The Bestel-Clement-Sorine sarcomere law as an active law (`Active law/Type
// = BCS`): the state (kc, tau_c, ec and the recent e1D) at each quadrature
// point, advanced
// by the implicit kernel BCSLaw (doc/bcs_time_discretisation.md).
#ifndef sarcomere_active_laws_bcs_active_law_h
#define sarcomere_active_laws_bcs_active_law_h

#include <deal.II/base/function_parser.h>

#include <sarcomere/active_laws/active_law.h>
#include <sarcomere/active_laws/bcs_law.h>

#include <memory>

namespace sarcomere
{
  class BCSActiveLaw : public ActiveLaw
  {
  public:
    static void
    declare_parameters(ParameterHandler &prm);

    void
    parse_parameters(ParameterHandler &prm) override;

    // Td, APD and hp drive the piecewise constant command only.
    bool
    uses_activation() const override
    {
      return !smooth_command;
    }

    std::vector<std::string>
    state_names() const override;

    // kc, tau_c and ec; the rest is the strain history of the mid-point
    // scheme.
    unsigned int
    n_output_states() const override
    {
      return 3;
    }

    void
    initialize(const ActivePoint   &point,
               std::vector<double> &state) const override;

    ActiveStress
    stress(const ActivePoint         &point,
           const std::vector<double> &state,
           const double               fibre_strain,
           const StepInfo            &step,
           std::vector<double>       *trial) const override;

    // The quadrature-point kernel.
    const BCSLaw &
    kernel() const
    {
      return *law;
    }

    // The state vector of the driver as the kernel's state, and back.
    static BCSState
    to_state(const std::vector<double> &state);
    static void
    from_state(const BCSState &bcs_state, std::vector<double> &state);

  private:
    std::unique_ptr<BCSLaw>            law;
    std::unique_ptr<SigmoidCommand>    smooth_command;    // nullptr: (C1)
    std::unique_ptr<FunctionParser<3>> initial_condition; // kc; tau_c
  };
} // namespace sarcomere

#endif
