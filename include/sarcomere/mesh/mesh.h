// Meshes: the built-in box (hexahedra or tetrahedra) and Gmsh files.
#ifndef sarcomere_mesh_mesh_h
#define sarcomere_mesh_mesh_h

#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/point.h>
#include <deal.II/grid/tria.h>

#include <sarcomere/mesh/truncated_ellipsoid.h>

#include <string>
#include <vector>

namespace sarcomere
{
  using namespace dealii;

  struct MeshParameters
  {
    std::string               type; // box | box tetrahedra | gmsh | truncated ellipsoid
    Point<3>                  lower_corner;  // box
    Point<3>                  upper_corner;  // box
    std::vector<unsigned int> subdivisions;  // box, per direction
    std::string               file_name;     // gmsh, absolute after parsing
    unsigned int              global_refinements;
    double                    distortion;    // random interior distortion
    double                    scaling;       // applied to vertex coordinates
    TruncatedEllipsoid        ellipsoid;     // truncated ellipsoid
    unsigned int              ellipsoid_transmural_cells;
    unsigned int              ellipsoid_surface_refinements;

    static void
    declare_parameters(ParameterHandler &prm);
    // `scene_directory` resolves relative file names.
    void
    parse_parameters(ParameterHandler &prm, const std::string &scene_directory);
  };

  // Box boundary ids: x=lower 0, x=upper 1, y=lower 2, y=upper 3, z=lower 4,
  // z=upper 5. Gmsh meshes take their boundary ids from physical surface tags.
  // Truncated ellipsoid: base 0, endocardium 1, epicardium 2
  // (doc/geometry.md), with manifolds that keep refined and quadratic cells
  // on the exact surfaces.
  void
  make_mesh(const MeshParameters &parameters, Triangulation<3> &triangulation);
} // namespace sarcomere

#endif
