#include <deal.II/base/mpi.h>

#include <sarcomere/postprocessing/active_stress.h>

#include <algorithm>
#include <limits>

namespace sarcomere
{
  std::vector<double>
  ActiveStressStatistics::stresses() const
  {
    std::vector<double> result;
    for (const PointHistory *point : access.point_history().all_points())
      result.push_back(point->active_stress);
    return result;
  }

  std::vector<double>
  ActiveStressStatistics::values() const
  {
    double      sum = 0, max = -std::numeric_limits<double>::max();
    const auto &points = access.point_history().all_points();
    for (const PointHistory *point : points)
      {
        sum += point->active_stress;
        max = std::max(max, point->active_stress);
      }
    const MPI_Comm comm = access.discretisation().mpi_communicator;
    return {Utilities::MPI::sum(sum, comm) /
              Utilities::MPI::sum(double(points.size()), comm),
            Utilities::MPI::max(max, comm)};
  }
} // namespace sarcomere
