// The volumes of the scene's cavities (Cavities/Boundary ids), each
// enclosed by its wall and the plane through its base point (eq. 5.1), and
// the pressures of the coupled ones: the columns NAME_volume and
// NAME_pressure.
#ifndef sarcomere_postprocessing_cavity_volume_h
#define sarcomere_postprocessing_cavity_volume_h

#include <sarcomere/cavities/cavity.h>
#include <sarcomere/postprocessing/solver_access.h>

namespace sarcomere
{
  // V_k(u) of every cavity, summed over the ranks; `u` with the ghost
  // entries of the locally owned cells.
  std::vector<double>
  measure_cavity_volumes(const Discretisation      &discretisation,
                         const VectorType          &u,
                         const std::vector<Cavity> &cavities);

  class CavityStatistics : public Postprocessor
  {
  public:
    using Postprocessor::Postprocessor;

    std::vector<StatisticsColumn>
    columns() const override;

    std::vector<double>
    values() const override;
  };
} // namespace sarcomere

#endif
