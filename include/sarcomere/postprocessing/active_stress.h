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

    std::vector<std::string>
    columns() const override
    {
      return {"mean_active_stress", "max_active_stress"};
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
