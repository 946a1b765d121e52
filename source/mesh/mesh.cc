// make_mesh(): the box builders and the dispatch to the truncated ellipsoid
// (truncated_ellipsoid.cc) and the file readers (mesh_files.cc); every mesh
// goes through the cell check (cell_check.cc) and the memory estimate
// (memory_estimate.cc) before it is refined.
#include <deal.II/base/utilities.h>
#include <deal.II/grid/grid_generator.h>
#include <deal.II/grid/grid_tools.h>

#include <sarcomere/mesh/cell_check.h>
#include <sarcomere/mesh/mesh.h>
#include <sarcomere/mesh/mesh_files.h>

#include <cmath>
#include <string>

namespace sarcomere
{
  void
  make_mesh(const MeshParameters &parameters, Triangulation<3> &triangulation)
  {
    triangulation.clear();
    const double refined = std::pow(8., parameters.global_refinements);
    parameters.check_memory();
    if (parameters.type == "box")
      GridGenerator::subdivided_hyper_rectangle(triangulation,
                                                parameters.subdivisions,
                                                parameters.lower_corner,
                                                parameters.upper_corner,
                                                /*colorize=*/true);
    else if (parameters.type == "box tetrahedra")
      {
        GridGenerator::subdivided_hyper_rectangle_with_simplices(
          triangulation,
          parameters.subdivisions,
          parameters.lower_corner,
          parameters.upper_corner);
        // deal.II 9.4 does not colorize simplex boxes: set the ids of the
        // hexahedral box from the face centres.
        const Tensor<1, 3> size =
          parameters.upper_corner - parameters.lower_corner;
        for (const auto &face : triangulation.active_face_iterators())
          if (face->at_boundary())
            for (unsigned int d = 0; d < 3; ++d)
              {
                const double x = face->center()[d];
                if (std::abs(x - parameters.lower_corner[d]) < 1e-10 * size[d])
                  face->set_boundary_id(2 * d);
                else if (std::abs(x - parameters.upper_corner[d]) <
                         1e-10 * size[d])
                  face->set_boundary_id(2 * d + 1);
              }
      }
    else if (parameters.type == "truncated ellipsoid")
      {
        make_truncated_ellipsoid(triangulation,
                                 parameters.ellipsoid,
                                 parameters.ellipsoid_transmural_cells,
                                 parameters.ellipsoid_surface_refinements);
        check_cells(triangulation,
                    "The truncated ellipsoid of the Mesh subsection",
                    "");
      }
    else
      {
        // A .vtu/.xdmf file (Type = file) or a Gmsh file: checked alike
        // once read, the cells named by their place in the file.
        std::string numbering;
        if (parameters.type == "file")
          {
            read_mesh_file(parameters, triangulation);
            numbering = "volume cells";
          }
        else
          {
            read_gmsh_file(parameters, triangulation);
            numbering = "volume elements";
          }
        check_cells(triangulation,
                    "The mesh file " + parameters.file_name +
                      " (Mesh/File name)",
                    " (" + numbering +
                      " counted from 0 in the order of the file)");
        parameters.check_memory(
          triangulation.n_active_cells() * refined,
          triangulation.all_reference_cells_are_simplex(),
          "The " + std::to_string(triangulation.n_active_cells()) +
            " cells of the mesh file " + parameters.file_name +
            " (Mesh/File name) and Mesh/Global refinements = " +
            std::to_string(parameters.global_refinements));
      }
    if (parameters.scaling != 1.0)
      GridTools::scale(parameters.scaling, triangulation);
    triangulation.refine_global(parameters.global_refinements);
    if (parameters.distortion > 0)
      {
        GridTools::distort_random(parameters.distortion,
                                  triangulation,
                                  /*keep_boundary=*/true,
                                  /*seed=*/42);
        check_cells(triangulation,
                    "Mesh/Distortion = " +
                      Utilities::to_string(parameters.distortion) +
                      " distorts the mesh too much",
                    " (active cells counted from 0)");
      }
  }
} // namespace sarcomere
