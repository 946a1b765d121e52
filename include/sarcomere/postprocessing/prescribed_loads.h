// The prescribed loads at the accepted time, as given in the scene (not as
// the solver responds to them): the follower pressure of Boundary
// conditions/Pressure, averaged over the reference area of the Pressure
// boundary ids (its value, if it is uniform), and the active tension of a
// law that prescribes it (prescribed tension, twitch tension), averaged over
// the quadrature points.
#ifndef sarcomere_postprocessing_prescribed_loads_h
#define sarcomere_postprocessing_prescribed_loads_h


#include <sarcomere/postprocessing/solver_access.h>
#include <sarcomere/utilities/space_time_function.h>

#include <memory>

namespace sarcomere
{
  class PrescribedLoads : public Postprocessor
  {
  public:
    explicit PrescribedLoads(const SolverAccess &access);

    // Whether the scene prescribes any load this postprocessor reports.
    bool
    empty() const
    {
      return !pressure && !tension;
    }

    std::vector<StatisticsColumn>
    columns() const override;

    std::vector<double>
    values() const override;

  private:
    std::unique_ptr<SpaceTimeFunction> pressure; // with Pressure boundary ids
    bool                               tension = false;
  };
} // namespace sarcomere

#endif
