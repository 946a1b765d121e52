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
        std::ostringstream where;
        where << x;
        AssertThrow(found_cell,
                    ExcMessage("Postprocessing/Points: the point '" + label +
                               "' (" + where.str() +
                               ") lies outside the mesh."));
        located.push_back(point);
      }
  }

  std::vector<std::string>
  TrackedPoints::columns() const
  {
    std::vector<std::string> names;
    for (const auto &[label, x] : access.scene().output.points)
      for (const char *c : {":x", ":y", ":z"})
        names.push_back(label + c);
    return names;
  }

  std::vector<Point<3>>
  TrackedPoints::positions() const
  {
    const Discretisation     &d = access.discretisation();
    std::vector<Point<3>>     result;
    std::vector<Tensor<1, 3>> u(1);
    for (const LocatedPoint &point : located)
      {
        FEValues<3> fe_values(*d.mapping,
                              *d.fe,
                              Quadrature<3>(point.reference_point),
                              update_values | update_quadrature_points);
        fe_values.reinit(point.cell);
        fe_values[FEValuesExtractors::Vector(0)].get_function_values(
          access.solution(), u);
        result.push_back(fe_values.quadrature_point(0) + u[0]);
      }
    return result;
  }

  std::vector<double>
  TrackedPoints::values() const
  {
    std::vector<double> result;
    for (const Point<3> &x : positions())
      for (unsigned int d = 0; d < 3; ++d)
        result.push_back(x[d]);
    return result;
  }
} // namespace sarcomere
