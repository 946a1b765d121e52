// Mean and maximum of sigma1D over the quadrature points.
#ifndef sarcomere_postprocessing_active_stress_h
#define sarcomere_postprocessing_active_stress_h

#include <sarcomere/postprocessing/solver_access.h>

namespace sarcomere
{
  class ActiveStressStatistics : public Postprocessor
  {
  public:
    using Postprocessor::Postprocessor;

    std::vector<StatisticsColumn>
    columns() const override
    {
      return {{"mean_active_stress",
               Quantity::stress,
               "sigma1D, the active fibre stress (1st Piola-Kirchhoff "
               "per fibre), averaged over the quadrature points"},
              {"max_active_stress",
               Quantity::stress,
               "the largest sigma1D of all quadrature points"}};
    }

    std::vector<double>
    values() const override;

    // sigma1D at every quadrature point of the locally owned cells in the
    // last accepted state.
    std::vector<double>
    stresses() const;
  };
} // namespace sarcomere

#endif
