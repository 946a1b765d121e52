// The fibres and the sheets of the truncated ellipsoid of the ventricle
// (doc/geometry.md). Each section below was a test program of its own; its
// lines in the output carry its name.
#include <deal.II/base/numbers.h>
#include <deal.II/grid/grid_generator.h>
#include <deal.II/grid/tria_accessor.h>
#include <deal.II/grid/tria_iterator.h>

#include <sarcomere/mesh/truncated_ellipsoid.h>
#include <sarcomere/scene.h>
#include <sarcomere/solver/discretisation.h>
#include <sarcomere/solver/point_history.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>

#include "tests.h"

// The transmural coordinate and the Land 2015 Problem 3 helix fibre (alpha =
// 90 deg at the endocardium, -90 deg at the epicardium): t on the surfaces,
// and at sample points t, |f|, f tangent to the ellipsoid t, and the angle of
// f against the circumferential direction, including at and near the apex.
namespace fibres_check
{
  using namespace sarcomere;

  namespace
  {
    const TruncatedEllipsoid geometry;

    Point<3>
    ellipsoid_point(const double t, const double u, const double v)
    {
      const double rs = geometry.short_radius(t), rl = geometry.long_radius(t);
      return Point<3>(rs * std::sin(u) * std::cos(v),
                      rs * std::sin(u) * std::sin(v),
                      rl * std::cos(u));
    }

    // Rounds to 1e-10 so that round-off (and -0) does not show in the output.
    double
    rounded(const double x)
    {
      return std::round(x * 1e10) / 1e10 + 0.;
    }

    std::string
    label(const std::string &name, const double value)
    {
      std::ostringstream out;
      out << name << " " << value;
      return out.str();
    }

    // Checks and prints f at x. The circumferential direction c = (-y, x, 0)
    // / rho and the meridional m = c x n (n the normal of the ellipsoid t,
    // m points to the apex like dx/du) are built here independently of the
    // library; on the axis they are undefined and f itself is printed.
    void
    check_fibre(const std::string &label, const Point<3> &x)
    {
      const Tensor<1, 3> f = helix_fibre_direction(x, geometry, 90., -90.);
      const double       t = geometry.transmural_coordinate(x);
      const bool         finite =
        std::isfinite(f[0]) && std::isfinite(f[1]) && std::isfinite(f[2]);
      const double rs = geometry.short_radius(t), rl = geometry.long_radius(t);
      Tensor<1, 3> n({x[0] / (rs * rs), x[1] / (rs * rs), x[2] / (rl * rl)});
      n /= n.norm();

      deallog << label << ": t " << rounded(t) << ", finite "
              << (finite ? "yes" : "no") << ", | |f| - 1 | < 1e-14 "
              << (std::abs(f.norm() - 1.) < 1e-14 ? "yes" : "no")
              << ", |f.n| < 1e-12 " << (std::abs(f * n) < 1e-12 ? "yes" : "no");
      const double rho = std::hypot(x[0], x[1]);
      if (rho > 0)
        {
          const Tensor<1, 3> c({-x[1] / rho, x[0] / rho, 0.});
          const Tensor<1, 3> m = cross_product_3d(c, n);
          const double angle   = std::atan2(f * m, f * c) * 180. / numbers::PI;
          deallog << ", angle to circumferential " << rounded(angle)
                  << " deg (expected " << rounded(90. - 180. * t) << ")";
        }
      else
        deallog << ", f = " << rounded(f[0]) << " " << rounded(f[1]) << " "
                << rounded(f[2]);
      deallog << std::endl;
    }
  } // namespace

  void
  run()
  {
    deallog.precision(6);

    // t on the endocardium and epicardium, over a grid of (u, v) from the apex
    // to the base.
    {
      double max_endo = 0, max_epi = 0;
      for (unsigned int i = 0; i <= 40; ++i)
        for (unsigned int j = 0; j < 16; ++j)
          {
            const double v = 2. * numbers::PI * j / 16.;
            for (const double t : {0., 1.})
              {
                const double u_base =
                  std::acos(geometry.base_z / geometry.long_radius(t));
                const double u = numbers::PI - (numbers::PI - u_base) * i / 40.;
                const double error = std::abs(
                  geometry.transmural_coordinate(ellipsoid_point(t, u, v)) - t);
                (t == 0. ? max_endo : max_epi) =
                  std::max(t == 0. ? max_endo : max_epi, error);
              }
          }
      deallog << "endocardium: max |t - 0| < 1e-14: "
              << (max_endo < 1e-14 ? "yes" : "no") << std::endl;
      deallog << "epicardium: max |t - 1| < 1e-14: "
              << (max_epi < 1e-14 ? "yes" : "no") << std::endl;
    }

    // Through the wall at mid-ventricle (u = 2) and at the base.
    for (const double t : {0., 0.25, 0.5, 0.75, 1.})
      check_fibre(label("mid-ventricle, t =", t), ellipsoid_point(t, 2., 0.7));
    for (const double t : {0., 0.5, 1.})
      check_fibre(label("base, t =", t),
                  ellipsoid_point(t,
                                  std::acos(geometry.base_z /
                                            geometry.long_radius(t)),
                                  -2.5));
    // Approaching the apex on the ellipsoid t = 0.25 (alpha = 45 deg), then on
    // the axis.
    for (const double distance : {1e-2, 1e-6, 1e-10, 1e-14})
      check_fibre(label("near apex, t = 0.25, pi - u =", distance),
                  ellipsoid_point(0.25, numbers::PI - distance, 1.1));
    check_fibre("near apex, t = 0.25, x = (1e-200, 0, -17.75)",
                Point<3>(1e-200, 0., -17.75));
    check_fibre("endocardial apex", Point<3>(0., 0., -17.));
    check_fibre("mid-wall apex", Point<3>(0., 0., -18.5));
    check_fibre("epicardial apex", Point<3>(0., 0., -20.));
  }
} // namespace fibres_check

// The sheet direction s0 of the material frame (Fibres/Sheet source):
// on the truncated ellipsoid with the helix fibres and the transmural
// sheets, at every quadrature point s0 is a unit vector orthogonal to f0 and
// parallel to the outward normal of the ellipsoid t = const through the
// point (computed here by bisection, independently of the library); sheet
// files per cell and per vertex read back; and the messages of bad sheet
// input.
namespace sheets_check
{
  using namespace sarcomere;

  namespace
  {
    const TruncatedEllipsoid geometry; // the defaults of the Mesh subsection

    // The outward unit normal of the ellipsoid t through x, with t found by
    // bisection of (x^2 + y^2) / rs(t)^2 + z^2 / rl(t)^2 = 1 on [-1, 2].
    Tensor<1, 3>
    exact_normal(const Point<3> &x)
    {
      const auto g = [&](const double t) {
        const double rs = geometry.short_radius(t),
                     rl = geometry.long_radius(t);
        return (x[0] * x[0] + x[1] * x[1]) / (rs * rs) +
               x[2] * x[2] / (rl * rl) - 1.;
      };
      double low = -1, high = 2; // g(low) > 0 > g(high) in the wall
      for (unsigned int i = 0; i < 200; ++i)
        {
          const double middle          = 0.5 * (low + high);
          (g(middle) > 0 ? low : high) = middle;
        }
      const double t  = 0.5 * (low + high);
      const double rs = geometry.short_radius(t), rl = geometry.long_radius(t);
      Tensor<1, 3> n({x[0] / (rs * rs), x[1] / (rs * rs), x[2] / (rl * rl)});
      return n / n.norm();
    }

    const std::string ellipsoid_scene =
      "subsection Mesh\n set Type = truncated ellipsoid\nend\n"
      "subsection Materials\n set Passive law = Holzapfel-Ogden\n"
      " set Incompressibility = penalty\n set Bulk modulus = 1e5\nend\n"
      "subsection Fibres\n set Source = ellipsoid helix\nend\n"
      "subsection Boundary conditions\n set Dirichlet = 0: xyz\nend\n"
      "subsection Output\n set Print timing = false\nend\n";

    // The quadrature-point history of the scene `text` with the `overrides`,
    // and a function of it: `check(discretisation, history)`.
    void
    with_history(
      const std::string                                         &text,
      const std::vector<std::string>                            &overrides,
      const std::function<void(const Discretisation &,
                               const QuadraturePointHistory &)> &check)
    {
      write_file("scene.prm", text);
      Scene scene;
      scene.read("scene.prm", overrides);
      Discretisation discretisation(scene);
      discretisation.setup();
      QuadraturePointHistory history;
      history.setup(scene, discretisation);
      check(discretisation, history);
    }

    std::string
    yes_no(const bool value)
    {
      return value ? "yes" : "NO";
    }

    // `sheet` orthogonalised against the unit `fibre`, normalised.
    Tensor<1, 3>
    orthogonalised(Tensor<1, 3> sheet, const Tensor<1, 3> &fibre)
    {
      sheet -= (sheet * fibre) * fibre;
      return sheet / sheet.norm();
    }

    std::string
    vector_line(const Tensor<1, 3> &v)
    {
      std::ostringstream line;
      line << std::setprecision(17) << v[0] << ' ' << v[1] << ' ' << v[2]
           << '\n';
      return line.str();
    }

    // Bad input, as in bad_input.cc: the exit status and the message.
    void
    run_case(const std::string &name,
             const std::string &scene,
             const std::string &extra = "")
    {
      write_file("case.prm", scene);
      std::string       output;
      const int         status = run_sarcomere("case.prm " + extra, output);
      const std::string cwd    = std::filesystem::current_path().string();
      output                   = replace_all(output, cwd + "/", "");
      while (!output.empty() && output.back() == '\n')
        output.pop_back();
      deallog << name << ": exit status " << status << std::endl
              << output << std::endl;
    }
  } // namespace

  void
  run()
  {
    deallog.precision(2);

    // 1. Transmural sheets on the helix fibres.
    std::vector<Tensor<1, 3>> transmural_sheets; // point by point
    with_history(
      ellipsoid_scene,
      {"Fibres/Sheet source=ellipsoid transmural"},
      [&](const Discretisation &, const QuadraturePointHistory &history) {
        double max_fs = 0, max_unit = 0, max_cross = 0, max_normal = 0;
        bool   outward = true;
        for (const PointHistory *point : history.all_points())
          {
            const MaterialFrame &frame = point->frame;
            const Tensor<1, 3>   n     = exact_normal(point->active.position);
            max_fs   = std::max(max_fs, std::abs(frame.fibre * frame.sheet));
            max_unit = std::max(max_unit, std::abs(frame.sheet.norm() - 1.));
            max_cross =
              std::max(max_cross, cross_product_3d(frame.sheet, n).norm());
            outward    = outward && frame.sheet * n > 0;
            max_normal = std::max({max_normal,
                                   std::abs(frame.normal.norm() - 1.),
                                   std::abs(frame.normal * frame.fibre),
                                   std::abs(frame.normal * frame.sheet)});
            transmural_sheets.push_back(frame.sheet);
          }
        deallog << "transmural sheets at " << history.all_points().size()
                << " quadrature points: max |f0.s0| < 1e-12 "
                << yes_no(max_fs < 1e-12) << ", max | |s0| - 1 | < 1e-14 "
                << yes_no(max_unit < 1e-14) << ", max |s0 x n_exact| < 1e-12 "
                << yes_no(max_cross < 1e-12) << ", s0.n_exact > 0 "
                << yes_no(outward)
                << ", n0 unit and orthogonal to f0, s0 (1e-14) "
                << yes_no(max_normal < 1e-14) << std::endl;
      });

    // 2. A per-cell sheet file (the exact normal at each cell centre) reads
    // back as those vectors, orthogonalised against the fibre; a per-vertex
    // file of the exact normals gives sheets close to the transmural ones.
    {
      std::string per_cell, per_vertex;
      {
        Triangulation<3> mesh;
        make_truncated_ellipsoid(mesh, geometry, 2, 2);
        for (const auto &cell : mesh.active_cell_iterators())
          per_cell += vector_line(exact_normal(cell->center(true)));
        for (const Point<3> &vertex : mesh.get_vertices())
          per_vertex += vector_line(exact_normal(vertex));
      }
      write_file("sheets_cells.txt", per_cell);
      write_file("sheets_vertices.txt", per_vertex);
      with_history(
        ellipsoid_scene,
        {"Fibres/Sheet source=file",
         "Fibres/Sheet file name=sheets_cells.txt",
         "Fibres/File data=per cell"},
        [&](const Discretisation         &discretisation,
            const QuadraturePointHistory &history) {
          std::istringstream in(per_cell);
          double             max_error = 0;
          for (const auto &cell :
               discretisation.triangulation.active_cell_iterators())
            {
              Tensor<1, 3> v;
              in >> v[0] >> v[1] >> v[2];
              PointHistory *const *points = history.cell_points(cell);
              for (unsigned int q = 0; q < discretisation.quadrature.size();
                   ++q)
                max_error = std::max(max_error,
                                     (points[q]->frame.sheet -
                                      orthogonalised(v, points[q]->frame.fibre))
                                       .norm());
            }
          deallog << "per-cell sheet file: s0 = the file's vectors "
                     "orthogonalised against f0 (1e-14) "
                  << yes_no(max_error < 1e-14) << std::endl;
        });
      with_history(
        ellipsoid_scene,
        {"Fibres/Sheet source=file",
         "Fibres/Sheet file name=sheets_vertices.txt"},
        [&](const Discretisation &, const QuadraturePointHistory &history) {
          double       max_angle = 0, max_fs = 0;
          unsigned int i = 0;
          for (const PointHistory *point : history.all_points())
            {
              const MaterialFrame &frame = point->frame;
              max_fs    = std::max(max_fs, std::abs(frame.fibre * frame.sheet));
              max_angle = std::max(
                max_angle,
                std::atan2(
                  cross_product_3d(frame.sheet, transmural_sheets[i]).norm(),
                  frame.sheet * transmural_sheets[i]));
              ++i;
            }
          deallog << "per-vertex sheet file of the exact normals: max |f0.s0| "
                     "< 1e-12 "
                  << yes_no(max_fs < 1e-12)
                  << ", largest angle to the transmural sheet "
                  << max_angle * 180. / numbers::PI << " deg" << std::endl;
        });
    }

    // 3. On a box, per-vertex sheets of a linear field are interpolated
    // exactly: s0 = n(s(x) - (s(x).f0) f0) at the quadrature points.
    {
      const std::string box =
        "subsection Mesh\n set Subdivisions = 2, 2, 1\n"
        " set Upper corner = 2, 1, 0.5\nend\n"
        "subsection Fibres\n set Direction = 1; 0.5; 0\n"
        " set Sheet source = file\n set Sheet file name = sheets_linear.txt\n"
        "end\n"
        "subsection Output\n set Print timing = false\nend\n";
      const auto sheet = [](const Point<3> &x) {
        return Tensor<1, 3>({0.3 * x[0], 1. + x[2], 0.5 + x[1] - x[0]});
      };
      Triangulation<3> mesh;
      GridGenerator::subdivided_hyper_rectangle(mesh,
                                                {2, 2, 1},
                                                Point<3>(),
                                                Point<3>(2, 1, 0.5));
      std::string text;
      for (const Point<3> &vertex : mesh.get_vertices())
        text += vector_line(sheet(vertex));
      write_file("sheets_linear.txt", text);
      with_history(
        box, {}, [&](const Discretisation &, const QuadraturePointHistory &h) {
          double max_error = 0;
          for (const PointHistory *point : h.all_points())
            max_error = std::max(max_error,
                                 (point->frame.sheet -
                                  orthogonalised(sheet(point->active.position),
                                                 point->frame.fibre))
                                   .norm());
          deallog << "per-vertex sheets of a linear field on a box: exact at "
                  << h.all_points().size() << " quadrature points (1e-14) "
                  << yes_no(max_error < 1e-14) << std::endl;
        });
    }

    // 4. Bad sheet input.
    const std::string good_scene =
      "subsection Mesh\n  set Subdivisions = 2, 1, 1\nend\n"
      "subsection Finite element\n  set Polynomial degree = 1\nend\n"
      "subsection Boundary conditions\n  set Dirichlet = 0: xyz\n"
      "  set Pressure boundary ids = 4\n  set Pressure = 0.01*t\nend\n"
      "subsection Time\n  set Time step = 0.5\nend\n"
      "subsection Output\n  set Directory = results\n"
      "  set Print timing = false\nend\n";
    const std::string holzapfel_ogden =
      good_scene + "subsection Materials\n  set Passive law = Holzapfel-Ogden\n"
                   "  set Incompressibility = penalty\n"
                   "  set Bulk modulus = 1e5\nend\n";
    const std::string file = "--set \"Fibres/Sheet source=file\" ";
    run_case("Holzapfel-Ogden with the automatic sheet", holzapfel_ogden);
    {
      std::string output;
      write_file("case.prm", holzapfel_ogden);
      deallog << "Holzapfel-Ogden without sheet terms (as = afs = 0) and the "
                 "automatic sheet: exit status "
              << run_sarcomere("case.prm --set Materials/Holzapfel-Ogden/as=0 "
                               "--set Materials/Holzapfel-Ogden/afs=0",
                               output)
              << std::endl;
      write_file("sheets_good.txt", "0 1 0\n0 0.5 1\n");
      deallog
        << "Holzapfel-Ogden with a per-cell sheet file: exit status "
        << run_sarcomere("case.prm " + file +
                           "--set \"Fibres/Sheet file name=sheets_good.txt\""
                           " --set \"Fibres/File data=per cell\"",
                         output)
        << std::endl;
    }
    run_case("Sheet source = file without a file name", good_scene, file);
    run_case("missing sheet file",
             good_scene,
             file + "--set \"Fibres/Sheet file name=no_such_sheets.txt\"");
    write_file("sheets_short.txt", "0 1 0\n");
    run_case("sheet file of the wrong length",
             good_scene,
             file + "--set \"Fibres/Sheet file name=sheets_short.txt\"");
    write_file("sheets_nan.txt", "0 1 0\n0 nan 0\n");
    run_case("sheet file with NaN",
             good_scene,
             file + "--set \"Fibres/Sheet file name=sheets_nan.txt\" "
                    "--set \"Fibres/File data=per cell\"");
    write_file("sheets_zero.txt", "0 1 0\n0 0 0\n");
    run_case("zero sheet in a per-cell file",
             good_scene,
             file + "--set \"Fibres/Sheet file name=sheets_zero.txt\" "
                    "--set \"Fibres/File data=per cell\"");
    write_file("sheets_parallel_cells.txt", "2 0 0\n0 1 0\n");
    run_case("sheet parallel to the fibre in a per-cell file",
             good_scene,
             file +
               "--set \"Fibres/Sheet file name=sheets_parallel_cells.txt\" "
               "--set \"Fibres/File data=per cell\"");
    std::string parallel;
    for (unsigned int v = 0; v < 12; ++v)
      parallel += "1 1e-9 0\n";
    write_file("sheets_parallel.txt", parallel);
    run_case("per-vertex sheets within 1e-9 rad of the fibre",
             good_scene,
             file + "--set \"Fibres/Sheet file name=sheets_parallel.txt\"");
    run_case("transmural sheet parallel to the fibre",
             good_scene,
             "--set \"Fibres/Sheet source=ellipsoid transmural\" "
             "--set \"Fibres/Direction=x; y; z\" "
             "--set \"Mesh/Ellipsoid endocardial radii=7, 7\" "
             "--set \"Mesh/Ellipsoid epicardial radii=10, 10\"");
  }
} // namespace sheets_check

int
main()
{
  LogInitializer log(6);
  deallog.push("fibres");
  fibres_check::run();
  deallog.pop();
  deallog.push("sheets");
  sheets_check::run();
  deallog.pop();
}
