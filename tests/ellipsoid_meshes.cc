// The meshes of the truncated ellipsoid of the ventricle: hexahedra and Gmsh
// tetrahedra (doc/geometry.md), and the hexahedra in the geometry of the
// 2025 elastodynamics benchmark. Each section below was a test program of its
// own; its lines in the output carry its name.
#include <deal.II/base/quadrature_lib.h>
#include <deal.II/fe/fe_q.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/fe/mapping_q.h>
#include <deal.II/grid/grid_in.h>
#include <deal.II/grid/manifold.h>
#include <deal.II/grid/tria.h>

#include <sarcomere/mesh/truncated_ellipsoid.h>

#include <cmath>
#include <fstream>
#include <map>
#include <sstream>
#include <string>

#include "ellipsoid_surface.h"
#include "tests.h"

namespace
{
  // The tangents of the polar and apex charts of `tria` against finite
  // differences of their intermediate points, along every mesh edge of
  // each manifold.
  void
  check_chart_tangents(const Triangulation<3> &tria)
  {
    using sarcomere::TruncatedEllipsoid;
    for (const types::manifold_id id : {TruncatedEllipsoid::polar_manifold_id,
                                        TruncatedEllipsoid::apex_manifold_id})
      {
        double max_error = 0;
        for (const auto &cell : tria.active_cell_iterators())
          if (cell->manifold_id() == id)
            for (const unsigned int l : cell->line_indices())
              {
                const Manifold<3> &manifold = tria.get_manifold(id);
                const Point<3>     x1       = cell->line(l)->vertex(0);
                const Point<3>     x2       = cell->line(l)->vertex(1);
                const Tensor<1, 3> tangent =
                  manifold.get_tangent_vector(x1, x2);
                const double   epsilon = 1e-6;
                const Point<3> x_epsilon =
                  manifold.get_intermediate_point(x1, x2, epsilon);
                max_error =
                  std::max(max_error,
                           ((x_epsilon - x1) / epsilon - tangent).norm() /
                             tangent.norm());
              }
        deallog << "manifold " << int(id)
                << ": tangent vs finite difference, relative error < 1e-4: "
                << (max_error < 1e-4 ? "yes" : "no") << std::endl;
      }
  }
} // namespace

// The hexahedral mesh of the Land 2015 truncated ellipsoid: sizes, boundary
// vertices on their exact surfaces before and after refinement, MappingQ(2)
// boundary points, positive Jacobians, the chart gradients, and the wall
// volume against the closed form with its convergence under refinement.
namespace hex_mesh_check
{
  using namespace sarcomere;

  namespace
  {
    // Largest distance of the boundary vertices from their surfaces, per id.
    std::map<types::boundary_id, double>
    vertex_distances(const Triangulation<3> &tria)
    {
      std::map<types::boundary_id, double> distance;
      for (const auto &face : tria.active_face_iterators())
        if (face->at_boundary())
          for (const unsigned int v : face->vertex_indices())
            distance[face->boundary_id()] =
              std::max(distance[face->boundary_id()],
                       distance_from_surface(face->vertex(v),
                                             face->boundary_id()));
      return distance;
    }

    // The same for the MappingQ(2) images of face quadrature points: how well
    // the curved cells follow the surfaces.
    std::map<types::boundary_id, double>
    mapped_distances(const Triangulation<3> &tria, const Mapping<3> &mapping)
    {
      const FE_Q<3>                        fe(1);
      FEFaceValues<3>                      fe_face_values(mapping,
                                     fe,
                                     QGauss<2>(3),
                                     update_quadrature_points);
      std::map<types::boundary_id, double> distance;
      for (const auto &cell : tria.active_cell_iterators())
        for (const unsigned int f : cell->face_indices())
          if (cell->face(f)->at_boundary())
            {
              fe_face_values.reinit(cell, f);
              const types::boundary_id id = cell->face(f)->boundary_id();
              for (const Point<3> &x : fe_face_values.get_quadrature_points())
                distance[id] =
                  std::max(distance[id], distance_from_surface(x, id));
            }
      return distance;
    }

    struct VolumeAndQuality
    {
      double volume;
      double min_jxw;
      double min_jacobian_ratio; // min over cells of min det J / max det J
    };

    VolumeAndQuality
    integrate(const Triangulation<3> &tria, const Mapping<3> &mapping)
    {
      const FE_Q<3>    fe(1);
      const QGauss<3>  quadrature(4);
      FEValues<3>      fe_values(mapping, fe, quadrature, update_JxW_values);
      VolumeAndQuality result{0., 1e300, 1e300};
      for (const auto &cell : tria.active_cell_iterators())
        {
          fe_values.reinit(cell);
          double min_det = 1e300, max_det = -1e300;
          for (const unsigned int q : fe_values.quadrature_point_indices())
            {
              const double det = fe_values.JxW(q) / quadrature.weight(q);
              result.volume += fe_values.JxW(q);
              result.min_jxw = std::min(result.min_jxw, fe_values.JxW(q));
              min_det        = std::min(min_det, det);
              max_det        = std::max(max_det, det);
            }
          result.min_jacobian_ratio =
            std::min(result.min_jacobian_ratio, min_det / max_det);
        }
      return result;
    }

    void
    print_distances(const std::string                          &label,
                    const std::map<types::boundary_id, double> &distance)
    {
      for (const auto &[id, d] : distance)
        deallog << label << ", boundary id " << int(id)
                << ": max vertex distance from the surface < 1e-10: "
                << (d < 1e-10 ? "yes" : "no") << std::endl;
    }
  } // namespace

  void
  run()
  {
    deallog.precision(6);

    deallog << "exact wall volume [mm^3]: " << geometry.wall_volume()
            << std::endl;

    // Sizes: 5 * 4^n_refinements * n_transmural cells.
    for (const auto &[n_transmural, n_refinements] :
         std::vector<std::pair<unsigned int, unsigned int>>{
           {1, 0}, {1, 1}, {2, 2}, {3, 3}, {4, 4}})
      {
        Triangulation<3> tria;
        make_truncated_ellipsoid(tria, geometry, n_transmural, n_refinements);
        std::map<types::boundary_id, unsigned int> n_faces;
        for (const auto &face : tria.active_face_iterators())
          if (face->at_boundary())
            ++n_faces[face->boundary_id()];
        deallog << "n_transmural " << n_transmural << " n_refinements "
                << n_refinements << ": " << tria.n_active_cells() << " cells, "
                << tria.n_vertices()
                << " vertices, boundary faces (base, endo, "
                << "epi) " << n_faces[0] << " " << n_faces[1] << " "
                << n_faces[2] << std::endl;
      }

    // Boundary vertices on the exact surfaces, before and after refinement.
    {
      Triangulation<3> tria;
      make_truncated_ellipsoid(tria, geometry, 2, 2);
      print_distances("generated", vertex_distances(tria));
      tria.refine_global(1);
      print_distances("refined once", vertex_distances(tria));
      tria.refine_global(1);
      print_distances("refined twice", vertex_distances(tria));
    }

    // Chart gradients against finite differences, along a mesh edge of each
    // manifold.
    {
      Triangulation<3> tria;
      make_truncated_ellipsoid(tria, geometry, 1, 1);
      check_chart_tangents(tria);
    }

    // Wall volume, Jacobians and boundary fit under refinement.
    {
      Triangulation<3> tria;
      make_truncated_ellipsoid(tria, geometry, 1, 1);
      const MappingQ<3> mapping_q1(1), mapping_q2(2);
      double previous_error_q1 = 0, previous_error_q2 = 0, previous_fit = 0;
      for (unsigned int level = 0; level < 4; ++level)
        {
          if (level > 0)
            tria.refine_global(1);
          const VolumeAndQuality q1 = integrate(tria, mapping_q1);
          const VolumeAndQuality q2 = integrate(tria, mapping_q2);
          const double error_q1 = std::abs(q1.volume - geometry.wall_volume()) /
                                  geometry.wall_volume();
          const double error_q2 = std::abs(q2.volume - geometry.wall_volume()) /
                                  geometry.wall_volume();
          double fit = 0;
          for (const auto &[id, d] : mapped_distances(tria, mapping_q2))
            fit = std::max(fit, d);

          deallog << "refinement " << level << ": " << tria.n_active_cells()
                  << " cells" << std::endl;
          deallog << "  MappingQ(2): volume " << q2.volume
                  << ", relative error " << error_q2;
          if (level > 0)
            deallog << ", order " << std::log2(previous_error_q2 / error_q2);
          deallog << std::endl;
          deallog << "  MappingQ(2): min JxW > 0: "
                  << (q2.min_jxw > 0 ? "yes" : "no")
                  << ", min det J / max det J in a cell "
                  << q2.min_jacobian_ratio << std::endl;
          deallog << "  MappingQ(2): max distance of boundary quadrature "
                  << "points from their surface " << fit;
          if (level > 0)
            deallog << ", order " << std::log2(previous_fit / fit);
          deallog << std::endl;
          deallog << "  MappingQ(1): volume " << q1.volume
                  << ", relative error " << error_q1;
          if (level > 0)
            deallog << ", order " << std::log2(previous_error_q1 / error_q1);
          deallog << std::endl;
          previous_error_q1 = error_q1;
          previous_error_q2 = error_q2;
          previous_fit      = fit;
        }
    }
  }
} // namespace hex_mesh_check

// The committed Gmsh meshes of the Land 2015 truncated ellipsoid
// (meshes/ellipsoid_*.msh, from meshes/ellipsoid.geo), read as the project
// reads them (GridIn::read_msh on a stream): sizes, material and boundary
// ids, boundary vertices on their exact surfaces, and the wall volume of the
// linear tetrahedra against the closed form; then the same ids from the file
// reader (Gmsh API), which reads the group names instead of the tags.
namespace gmsh_meshes_check
{
  using namespace sarcomere;

  namespace
  {
    struct Summary
    {
      std::map<types::material_id, unsigned int> n_cells;
      std::map<types::boundary_id, unsigned int> n_faces;
      std::map<types::boundary_id, double>       distance;
      double                                     volume = 0;
    };

    Summary
    summarise(const Triangulation<3> &tria)
    {
      Summary summary;
      for (const auto &cell : tria.active_cell_iterators())
        {
          ++summary.n_cells[cell->material_id()];
          summary.volume += cell->measure();
        }
      for (const auto &face : tria.active_face_iterators())
        if (face->at_boundary())
          {
            const types::boundary_id id = face->boundary_id();
            ++summary.n_faces[id];
            for (const unsigned int v : face->vertex_indices())
              summary.distance[id] =
                std::max(summary.distance[id],
                         distance_from_surface(face->vertex(v), id));
          }
      return summary;
    }
  } // namespace

  void
  run()
  {
    deallog.precision(6);
    const double exact = geometry.wall_volume();
    deallog << "exact wall volume [mm^3]: " << exact << std::endl;

    for (const std::string name : {"coarse", "medium", "fine"})
      {
        const std::string file_name = std::string(SARCOMERE_SOURCE_DIR) +
                                      "/meshes/ellipsoid_" + name + ".msh";
        Triangulation<3> tria;
        {
          GridIn<3>     grid_in(tria);
          std::ifstream in(file_name);
          grid_in.read_msh(in);
        }
        const Summary summary = summarise(tria);

        deallog << name << ": " << tria.n_active_cells() << " cells ("
                << (tria.all_reference_cells_are_simplex() ? "tetrahedra" :
                                                             "not simplices")
                << "), " << tria.n_used_vertices() << " vertices" << std::endl;
        for (const auto &[material, n] : summary.n_cells)
          deallog << "  material id " << int(material) << ": " << n << " cells"
                  << std::endl;
        for (const auto &[id, n] : summary.n_faces)
          deallog << "  boundary id " << int(id) << ": " << n
                  << " faces, max vertex distance from the surface < 1e-10: "
                  << (summary.distance.at(id) < 1e-10 ? "yes" : "no")
                  << std::endl;
        deallog << "  volume " << summary.volume << ", relative error "
                << (summary.volume - exact) / exact << std::endl;

#ifdef DEAL_II_GMSH_WITH_API
        // The file reader goes through the Gmsh API and the group names.
        Triangulation<3> tria_api;
        {
          GridIn<3> grid_in(tria_api);
          grid_in.read_msh(file_name);
        }
        const Summary summary_api = summarise(tria_api);
        deallog << "  file reader (Gmsh API): same cells, material ids and "
                << "boundary ids: "
                << (summary_api.n_cells == summary.n_cells &&
                        summary_api.n_faces == summary.n_faces &&
                        std::abs(summary_api.volume - summary.volume) <
                          1e-10 * exact ?
                      "yes" :
                      "no")
                << std::endl;
#endif
      }
  }
} // namespace gmsh_meshes_check

// The same builder in the geometry and orientation of the 2025 cardiac
// elastodynamics benchmark: long axis x, radii 25, 90 (endocardium) and 35,
// 97 mm (epicardium), the base the cone between the rims at x = 90 * 5/17
// and 97 * 5/20 mm, boundary ids 1, 2, 3 as in its mesh
// (meshes/arostica2025/). Boundary vertices on their surfaces, the chart
// gradients, and under refinement with MappingQ(2) the cavity volume (the
// endocardium closed by the plane of its rim), the wall volume and the three
// areas against their exact values; the areas of the benchmark's own
// tetrahedral mesh (tests/data/arostica2025_reference.txt) for comparison.
namespace benchmark_hex_mesh_check
{
  using namespace sarcomere;

  namespace
  {
    TruncatedEllipsoid
    benchmark_geometry()
    {
      TruncatedEllipsoid g;
      g.endo_short = 25;
      g.endo_long  = 90;
      g.epi_short  = 35;
      g.epi_long   = 97;
      g.base_z     = 90. * 5. / 17.;
      g.epi_base_z = 97. * 5. / 20.;
      g.long_axis  = 0;
      g.base_id    = 3;
      return g;
    }

    const TruncatedEllipsoid benchmark = benchmark_geometry();

    // The radius of the base rim of the ellipsoid t.
    double
    rim_radius(const double t)
    {
      const double h = benchmark.base_height(t), rl = benchmark.long_radius(t);
      return benchmark.short_radius(t) * std::sqrt(1. - h * h / (rl * rl));
    }

    // To first order: |g| / |grad g| for the ellipsoids, the distance from
    // the straight line between the rims in the meridian plane for the base.
    double
    distance_from_surface(const Point<3> &x, const types::boundary_id id)
    {
      const double r = std::hypot(x[1], x[2]);
      if (id == benchmark.base_id)
        {
          const double h0 = benchmark.base_height(0), a0 = rim_radius(0);
          const double dh = benchmark.base_height(1) - h0,
                       da = rim_radius(1) - a0;
          return std::abs((x[0] - h0) * da - (r - a0) * dh) /
                 std::hypot(dh, da);
        }
      const double t  = id == TruncatedEllipsoid::endocardium_id ? 0. : 1.;
      const double rs = benchmark.short_radius(t),
                   rl = benchmark.long_radius(t);
      const double g  = r * r / (rs * rs) + x[0] * x[0] / (rl * rl) - 1.;
      return std::abs(g) /
             std::hypot(2. * r / (rs * rs), 2. * x[0] / (rl * rl));
    }

    // The exact areas: the ellipsoid t from the apex to its rim,
    // 2 pi int rs sin u |dX/du| du over u from acos(h / rl) to pi (Gauss,
    // exact to round-off), and the lateral area of the conical base.
    double
    cap_area(const double t)
    {
      const double rs    = benchmark.short_radius(t),
                   rl    = benchmark.long_radius(t);
      const double    u0 = std::acos(benchmark.base_height(t) / rl);
      const QGauss<1> gauss(40);
      double          area = 0;
      for (unsigned int q = 0; q < gauss.size(); ++q)
        {
          const double u = u0 + (numbers::PI - u0) * gauss.point(q)[0];
          area += gauss.weight(q) * (numbers::PI - u0) * 2. * numbers::PI * rs *
                  std::sin(u) * std::hypot(rl * std::sin(u), rs * std::cos(u));
        }
      return area;
    }

    double
    base_area()
    {
      const double a0 = rim_radius(0), a1 = rim_radius(1);
      return numbers::PI * (a0 + a1) *
             std::hypot(benchmark.base_height(1) - benchmark.base_height(0),
                        a1 - a0);
    }

    struct Measures
    {
      double                               cavity = 0, wall = 0;
      std::map<types::boundary_id, double> area;
    };

    // With `mapping`: the wall volume, the boundary areas, and the cavity
    // volume V = -1/3 int_endo (x - x_rim) . n dA (n the outward normal of
    // the wall; (x - x_rim) . n = 0 on the plane that closes the cavity).
    Measures
    measure(const Triangulation<3> &tria, const Mapping<3> &mapping)
    {
      const FE_Q<3>   fe(1);
      FEValues<3>     fe_values(mapping, fe, QGauss<3>(4), update_JxW_values);
      FEFaceValues<3> fe_face_values(mapping,
                                     fe,
                                     QGauss<2>(4),
                                     update_quadrature_points |
                                       update_normal_vectors |
                                       update_JxW_values);
      const Point<3>  x_rim(benchmark.base_height(0), 0, 0);
      Measures        m;
      for (const auto &cell : tria.active_cell_iterators())
        {
          fe_values.reinit(cell);
          for (const unsigned int q : fe_values.quadrature_point_indices())
            m.wall += fe_values.JxW(q);
          for (const unsigned int f : cell->face_indices())
            if (cell->face(f)->at_boundary())
              {
                fe_face_values.reinit(cell, f);
                const types::boundary_id id = cell->face(f)->boundary_id();
                for (const unsigned int q :
                     fe_face_values.quadrature_point_indices())
                  {
                    m.area[id] += fe_face_values.JxW(q);
                    if (id == TruncatedEllipsoid::endocardium_id)
                      m.cavity -= (fe_face_values.quadrature_point(q) - x_rim) *
                                  fe_face_values.normal_vector(q) *
                                  fe_face_values.JxW(q) / 3.;
                  }
              }
        }
      return m;
    }
  } // namespace

  void
  run()
  {
    const double exact_cavity = benchmark.cap_volume(0);
    const std::map<types::boundary_id, double> exact_area = {
      {TruncatedEllipsoid::endocardium_id, cap_area(0)},
      {TruncatedEllipsoid::epicardium_id, cap_area(1)},
      {benchmark.base_id, base_area()}};
    deallog << "rims at x = " << benchmark.base_height(0) << " (endocardium), "
            << benchmark.base_height(1) << " mm (epicardium); exact cavity "
            << "volume " << exact_cavity << " mm^3, wall volume "
            << benchmark.wall_volume() << " mm^3, areas (endo, epi, base) "
            << exact_area.at(1) << ", " << exact_area.at(2) << ", "
            << exact_area.at(3) << " mm^2" << std::endl;

    // The benchmark's own mesh, flat triangles.
    {
      std::ifstream in(std::string(SARCOMERE_SOURCE_DIR) +
                       "/tests/data/arostica2025_reference.txt");
      deallog << "tetrahedral mesh of the benchmark: area relative errors";
      for (std::string line; std::getline(in, line);)
        if (!line.empty() && line[0] != '#')
          {
            std::istringstream words(line);
            int                tag, n;
            double             area;
            words >> tag >> n >> area;
            deallog << ' ' << tag << ": "
                    << area * 1e6 / exact_area.at(tag) - 1.;
          }
      deallog << std::endl;
    }

    Triangulation<3> tria;
    make_truncated_ellipsoid(tria, benchmark, 1, 1);
    // Vertices on their surfaces, generated and refined.
    for (unsigned int k = 0; k < 3; ++k)
      {
        std::map<types::boundary_id, double> distance;
        for (const auto &face : tria.active_face_iterators())
          if (face->at_boundary())
            for (const unsigned int v : face->vertex_indices())
              distance[face->boundary_id()] =
                std::max(distance[face->boundary_id()],
                         distance_from_surface(face->vertex(v),
                                               face->boundary_id()));
        deallog << "refined " << k << " times: boundary ids";
        for (const auto &[id, d] : distance)
          deallog << ' ' << int(id) << " (vertices within 1e-10 mm: "
                  << (d < 1e-10 ? "yes" : "no") << ")";
        deallog << std::endl;
        tria.refine_global(1);
      }

    // Chart gradients against finite differences along the mesh edges.
    {
      make_truncated_ellipsoid(tria, benchmark, 1, 1);
      check_chart_tangents(tria);
    }

    // Volumes and areas under refinement, with their orders.
    make_truncated_ellipsoid(tria, benchmark, 1, 1);
    const MappingQ<3> mapping(2);
    Measures          previous;
    for (unsigned int level = 0; level < 4; ++level)
      {
        if (level > 0)
          tria.refine_global(1);
        const Measures m     = measure(tria, mapping);
        const auto     error = [](const double value, const double exact) {
          return std::abs(value - exact) / exact;
        };
        const auto report = [&](const std::string &name,
                                const double       value,
                                const double       before,
                                const double       exact) {
          deallog << ", " << name << ' ' << value << " (error "
                  << error(value, exact);
          if (level > 0)
            deallog << ", order "
                    << std::log2(error(before, exact) / error(value, exact));
          deallog << ')';
        };
        deallog << tria.n_active_cells() << " cells, MappingQ(2)";
        report("cavity volume", m.cavity, previous.cavity, exact_cavity);
        report("wall volume", m.wall, previous.wall, benchmark.wall_volume());
        deallog << std::endl;
        deallog << tria.n_active_cells() << " cells, MappingQ(2), areas";
        for (const auto &[id, exact] : exact_area)
          report(std::to_string(id),
                 m.area.at(id),
                 level > 0 ? previous.area.at(id) : 0.,
                 exact);
        deallog << std::endl;
        previous = m;
      }
  }
} // namespace benchmark_hex_mesh_check

int
main()
{
  LogInitializer log(6);
  deallog.push("hex_mesh");
  hex_mesh_check::run();
  deallog.pop();
  deallog.push("gmsh_meshes");
  gmsh_meshes_check::run();
  deallog.pop();
  deallog.push("benchmark_hex_mesh");
  benchmark_hex_mesh_check::run();
  deallog.pop();
}
