// No active stress: sigma1D = 0 (passive scenes).
#include <sarcomere/active_laws/active_law.h>

namespace sarcomere
{
  namespace
  {
    class NoActiveStress : public ActiveLaw
    {
    public:
      static void
      declare_parameters(ParameterHandler &)
      {}

      void
      parse_parameters(ParameterHandler &) override
      {}

      ActiveStress
      stress(const ActivePoint &,
             const std::vector<double> &,
             const double,
             const StepInfo &,
             std::vector<double> *) const override
      {
        return {};
      }
    };
  } // namespace
} // namespace sarcomere

SARCOMERE_REGISTER_ACTIVE_LAW(sarcomere::NoActiveStress,
                              "none",
                              "no active stress.")
