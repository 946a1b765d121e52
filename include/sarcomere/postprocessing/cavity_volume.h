// Volume of the cavity enclosed by Postprocessing/Cavity boundary ids and
// the closing plane through the Cavity base point (eq. 5.1).
#ifndef sarcomere_postprocessing_cavity_volume_h
#define sarcomere_postprocessing_cavity_volume_h

#include <sarcomere/postprocessing/solver_access.h>

namespace sarcomere
{
  class CavityVolume : public Postprocessor
  {
  public:
    using Postprocessor::Postprocessor;

    std::vector<StatisticsColumn>
    columns() const override
    {
      return {{"cavity_volume",
               Quantity::volume,
               "volume enclosed by Postprocessing/Cavity boundary ids and "
               "the closing plane through the Cavity base point, deformed"}};
    }

    std::vector<double>
    values() const override
    {
      return {volume()};
    }

    double
    volume() const;
  };
} // namespace sarcomere

#endif
