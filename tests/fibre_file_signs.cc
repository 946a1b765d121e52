// Per-vertex fibre and sheet files hold axes, not arrows: f0 and -f0 are the
// same fibre (the laws see f0 x f0), and fibre tools write either sign. On
// one hexahedron whose vertices hold directions a few degrees apart, a file
// with the signs alternating between vertices must give, at every
// quadrature point, the same fibre and sheet axes as the file with
// consistent signs. Interpolating the signed vectors instead would give
// axes tens of degrees off (or a cancellation).
#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/quadrature_lib.h>
#include <deal.II/fe/fe_q.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/fe/mapping_q.h>
#include <deal.II/grid/grid_generator.h>

#include <sarcomere/fibres/fibres.h>

#include <cmath>
#include <fstream>

#include "tests.h"

using namespace sarcomere;

namespace
{
  // A file with, at vertex v, sign_v (cos a_v, sin a_v, 0) for the fibres
  // (a_v = 3 v degrees) or sign_v (0, 0, 1) for the sheets.
  void
  write_vectors(const std::string &name, const bool sheets, const bool flip)
  {
    std::ofstream out(name);
    out.precision(17);
    for (unsigned int v = 0; v < 8; ++v)
      {
        const double sign = (flip && v % 2 == 1) ? -1. : 1.;
        const double a    = 3. * v * numbers::PI / 180.;
        if (sheets)
          out << 0. << ' ' << 0. << ' ' << sign << '\n';
        else
          out << sign * std::cos(a) << ' ' << sign * std::sin(a) << " 0\n";
      }
  }

  // The fibres and sheets at the Gauss points of the cube for the files
  // `fibre_file` and `sheet_file`.
  std::pair<std::vector<Tensor<1, 3>>, std::vector<Tensor<1, 3>>>
  axes(const Triangulation<3> &triangulation,
       const std::string      &fibre_file,
       const std::string      &sheet_file)
  {
    ParameterHandler prm;
    FibreParameters::declare_parameters(prm);
    prm.parse_input_from_string("subsection Fibres\n set Source = file\n"
                                " set File name = " +
                                fibre_file +
                                "\n set Sheet source = file\n"
                                " set Sheet file name = " +
                                sheet_file + "\nend\n");
    FibreParameters parameters;
    parameters.parse_parameters(prm, ".");
    const TruncatedEllipsoid ellipsoid;
    const FibreField fibre_field(parameters, triangulation, ellipsoid, {});
    const SheetField sheet_field(parameters, triangulation, ellipsoid, {});

    const FE_Q<3> fe(1);
    MappingQ<3>   mapping(1);
    FEValues<3>   values(mapping,
                       fe,
                       QGauss<3>(3),
                       update_values | update_quadrature_points);
    const auto    cell = triangulation.begin_active();
    values.reinit(cell);
    std::vector<Tensor<1, 3>> f, s;
    fibre_field.at_quadrature_points(cell, values, f);
    sheet_field.at_quadrature_points(cell, values, f, s);
    return {f, s};
  }

  // The largest angle [degrees] between the axes of the unit vectors `a`
  // and `b` (from |a x b|, which round-off does not swamp near 0).
  double
  largest_angle(const std::vector<Tensor<1, 3>> &a,
                const std::vector<Tensor<1, 3>> &b)
  {
    double angle = 0;
    for (unsigned int q = 0; q < a.size(); ++q)
      angle =
        std::max(angle,
                 std::asin(std::min(1., cross_product_3d(a[q], b[q]).norm())) *
                   180. / numbers::PI);
    return angle;
  }
} // namespace

int
main()
{
  LogInitializer   log(4, false);
  Triangulation<3> triangulation;
  GridGenerator::hyper_cube(triangulation);

  write_vectors("fibres_consistent.txt", false, false);
  write_vectors("fibres_alternating.txt", false, true);
  write_vectors("sheets_consistent.txt", true, false);
  write_vectors("sheets_alternating.txt", true, true);

  const auto consistent =
    axes(triangulation, "fibres_consistent.txt", "sheets_consistent.txt");
  const auto alternating =
    axes(triangulation, "fibres_alternating.txt", "sheets_alternating.txt");

  // The consistent file: the axes lie between the vertices' (0 to 21 deg
  // from x), unit length, sheets orthogonal.
  double largest_from_x = 0, worst_norm = 0, worst_orthogonality = 0;
  for (unsigned int q = 0; q < consistent.first.size(); ++q)
    {
      const Tensor<1, 3> &f = consistent.first[q], &s = consistent.second[q];
      largest_from_x =
        std::max(largest_from_x, std::atan2(f[1], f[0]) * 180. / numbers::PI);
      worst_norm = std::max(
        {worst_norm, std::abs(f.norm() - 1.), std::abs(s.norm() - 1.)});
      worst_orthogonality = std::max(worst_orthogonality, std::abs(f * s));
    }
  deallog << "consistent signs: fibres within 21 deg of x: "
          << (largest_from_x > 0 && largest_from_x < 21. ? "yes" : "no")
          << ", unit: " << (worst_norm < 1e-14 ? "yes" : "no")
          << ", sheets orthogonal: "
          << (worst_orthogonality < 1e-14 ? "yes" : "no") << std::endl;
  const double fibre_angle = largest_angle(consistent.first, alternating.first);
  const double sheet_angle =
    largest_angle(consistent.second, alternating.second);
  deallog << "alternating signs against consistent: fibre axes agree to 1e-6 "
             "deg: "
          << (fibre_angle < 1e-6 ? "yes" : "no")
          << ", sheet axes: " << (sheet_angle < 1e-6 ? "yes" : "no")
          << std::endl;
  if (fibre_angle >= 1e-6 || sheet_angle >= 1e-6)
    deallog << "  largest angle: fibres " << fibre_angle << " deg, sheets "
            << sheet_angle << " deg" << std::endl;
}
