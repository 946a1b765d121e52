#include <deal.II/base/exceptions.h>

#include <deal.II/base/quadrature_lib.h>
#include <deal.II/fe/fe_q.h>
#include <deal.II/fe/fe_simplex_p.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/fe/mapping_fe.h>
#include <deal.II/fe/mapping_q.h>

#include <sarcomere/mesh/cell_check.h>

#include <iomanip>
#include <memory>
#include <sstream>

namespace sarcomere
{
  void
  check_cells(const Triangulation<3> &triangulation,
              const std::string      &source,
              const std::string      &numbering)
  {
    if (triangulation.n_active_cells() == 0)
      return;
    const bool simplex = triangulation.all_reference_cells_are_simplex();
    if (!simplex && !triangulation.all_reference_cells_are_hyper_cube())
      return; // mixed meshes are refused elsewhere
    std::unique_ptr<Mapping<3>>       mapping;
    std::unique_ptr<FiniteElement<3>> fe;
    std::vector<Point<3>>             points;
    if (simplex)
      {
        mapping = std::make_unique<MappingFE<3>>(FE_SimplexP<3>(1));
        fe      = std::make_unique<FE_SimplexP<3>>(1);
        points  = {Point<3>(0.25, 0.25, 0.25)}; // the P1 map is affine
      }
    else
      {
        mapping = std::make_unique<MappingQ<3>>(1);
        fe      = std::make_unique<FE_Q<3>>(1);
        points  = QTrapezoid<3>().get_points();
        const QGauss<3> gauss(2);
        points.insert(points.end(),
                      gauss.get_points().begin(),
                      gauss.get_points().end());
        points.emplace_back(0.5, 0.5, 0.5);
      }
    const Quadrature<3> quadrature(points,
                                   std::vector<double>(points.size(), 1.));
    FEValues<3>         values(*mapping, *fe, quadrature, update_jacobians);
    for (const auto &cell : triangulation.active_cell_iterators())
      {
        values.reinit(cell);
        const double h = cell->diameter();
        for (unsigned int q = 0; q < points.size(); ++q)
          {
            const double det = determinant(Tensor<2, 3>(values.jacobian(q)));
            if (det > 1e-12 * h * h * h)
              continue;
            std::ostringstream message;
            message << std::setprecision(6) << source << ": cell "
                    << cell->index() << numbering << " is "
                    << (det < 0 ? "inverted or twisted" : "degenerate")
                    << ": the Jacobian determinant of its "
                    << (simplex ? "linear" : "trilinear") << " map is " << det
                    << " at the reference point (" << points[q][0] << ", "
                    << points[q][1] << ", " << points[q][2]
                    << "), where it must be positive. Its vertices:";
            for (const unsigned int v : cell->vertex_indices())
              message << " (" << cell->vertex(v)[0] << ", "
                      << cell->vertex(v)[1] << ", " << cell->vertex(v)[2]
                      << ")";
            message << ".";
            AssertThrow(false, ExcMessage(message.str()));
          }
      }
  }
} // namespace sarcomere
