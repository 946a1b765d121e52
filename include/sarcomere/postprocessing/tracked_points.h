// Deformed positions (or displacements) of the labelled points of
// Postprocessing/Points.
#ifndef sarcomere_postprocessing_tracked_points_h
#define sarcomere_postprocessing_tracked_points_h

#include <sarcomere/postprocessing/solver_access.h>

namespace sarcomere
{
  class TrackedPoints : public Postprocessor
  {
  public:
    // Finds the cell of each point; a point outside the mesh is an error
    // naming it.
    explicit TrackedPoints(const SolverAccess &access);

    std::vector<StatisticsColumn>
    columns() const override;

    std::vector<double>
    values() const override;

    std::vector<Point<3>>
    positions() const;

  private:
    struct LocatedPoint
    {
      typename DoFHandler<3>::active_cell_iterator cell;
      Point<3>                                     reference_point;
      unsigned int                                 owner = 0; // MPI rank
    };
    std::vector<LocatedPoint> located;
  };
} // namespace sarcomere

#endif
