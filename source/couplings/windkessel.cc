#include <sarcomere/couplings/windkessel.h>

#include <cmath>

namespace sarcomere
{
  WindkesselStep
  windkessel_step(const WindkesselParameters &parameters,
                  const double                compliance_pressure,
                  const double                dt)
  {
    const double R     = parameters.peripheral_resistance;
    const double decay = std::exp(-dt / (R * parameters.compliance));
    // -expm1 keeps 1 - e^{-x} accurate for small x.
    return {parameters.venous_pressure +
              (compliance_pressure - parameters.venous_pressure) * decay,
            -R * std::expm1(-dt / (R * parameters.compliance))};
  }
} // namespace sarcomere
