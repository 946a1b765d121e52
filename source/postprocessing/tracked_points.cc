#include <deal.II/base/mpi.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/grid/grid_tools.h>

#include <sarcomere/postprocessing/tracked_points.h>

#include <sstream>

namespace sarcomere
{
  TrackedPoints::TrackedPoints(const SolverAccess &access)
    : Postprocessor(access)
  {
    const Discretisation &d = access.discretisation();
    const unsigned int    rank =
      Utilities::MPI::this_mpi_process(d.mpi_communicator);
    const unsigned int n_ranks =
      Utilities::MPI::n_mpi_processes(d.mpi_communicator);
    for (const auto &[label, x] : access.scene().output.points)
      {
        LocatedPoint point;
        bool         found_cell = false;
        try
          {
            const auto found =
              GridTools::find_active_cell_around_point(*d.mapping,
                                                       d.triangulation,
                                                       x);
            found_cell = found.first.state() == IteratorState::valid;
            if (found_cell)
              {
                point.cell = typename DoFHandler<3>::active_cell_iterator(
                  &d.triangulation,
                  found.first->level(),
                  found.first->index(),
                  &d.dof_handler);
                point.reference_point = found.second;
              }
          }
        catch (...)
          {}
        // The point is evaluated on the lowest rank that owns a cell
        // around it.
        point.owner =
          Utilities::MPI::min(found_cell && point.cell->is_locally_owned() ?
                                rank :
                                n_ranks,
                              d.mpi_communicator);
        found_cell = point.owner < n_ranks;
        std::ostringstream where;
        where << x;
        AssertThrow(found_cell,
                    ExcMessage("Postprocessing/Points: the point '" + label +
                               "' (" + where.str() +
                               ") lies outside the mesh."));
        located.push_back(point);
      }
  }

  std::vector<StatisticsColumn>
  TrackedPoints::columns() const
  {
    std::vector<StatisticsColumn> names;
    const bool displacement = access.scene().output.point_displacement;
    for (const auto &[label, x] : access.scene().output.points)
      for (const char *c : {"x", "y", "z"})
        names.push_back({label + ':' + (displacement ? "u" : "") + c,
                         Quantity::length,
                         std::string(c) +
                           (displacement ? " of the displacement" :
                                           " of the deformed position") +
                           " of the point '" + label +
                           "' of Postprocessing/Points"});
    return names;
  }

  std::vector<Point<3>>
  TrackedPoints::positions() const
  {
    const Discretisation     &d = access.discretisation();
    std::vector<Point<3>>     result;
    std::vector<Tensor<1, 3>> u(1);
    const unsigned int        rank =
      Utilities::MPI::this_mpi_process(d.mpi_communicator);
    std::vector<double> coordinates(3 * located.size(), 0.);
    for (unsigned int i = 0; i < located.size(); ++i)
      if (located[i].owner == rank)
        {
          FEValues<3> fe_values(*d.mapping,
                                *d.fe,
                                Quadrature<3>(located[i].reference_point),
                                update_values | update_quadrature_points);
          fe_values.reinit(located[i].cell);
          fe_values[FEValuesExtractors::Vector(0)].get_function_values(
            access.solution(), u);
          for (unsigned int c = 0; c < 3; ++c)
            coordinates[3 * i + c] = fe_values.quadrature_point(0)[c] + u[0][c];
        }
    Utilities::MPI::sum(coordinates, d.mpi_communicator, coordinates);
    for (unsigned int i = 0; i < located.size(); ++i)
      result.emplace_back(coordinates[3 * i],
                          coordinates[3 * i + 1],
                          coordinates[3 * i + 2]);
    return result;
  }

  std::vector<double>
  TrackedPoints::values() const
  {
    std::vector<double> result;
    const auto         &points       = access.scene().output.points;
    const bool          displacement = access.scene().output.point_displacement;
    const std::vector<Point<3>> x    = positions();
    for (unsigned int i = 0; i < x.size(); ++i)
      for (unsigned int d = 0; d < 3; ++d)
        result.push_back(x[i][d] - (displacement ? points[i].second[d] : 0.));
    return result;
  }
} // namespace sarcomere
