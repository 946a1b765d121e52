// The meshes of the truncated ellipsoid of the ventricle: hexahedra and Gmsh
// tetrahedra (doc/geometry.md). Each section below was a test program of its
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
#include <string>

#include "ellipsoid_surface.h"
#include "tests.h"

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
}
