// The committed Gmsh meshes of the Land 2015 truncated ellipsoid
// (meshes/ellipsoid_*.msh, from meshes/ellipsoid.geo), read as the project
// reads them (GridIn::read_msh on a stream): sizes, material and boundary
// ids, boundary vertices on their exact surfaces, and the wall volume of the
// linear tetrahedra against the closed form; then the same ids from the file
// reader (Gmsh API), which reads the group names instead of the tags.
#include <deal.II/grid/grid_in.h>
#include <deal.II/grid/tria.h>

#include <sarcomere/mesh/truncated_ellipsoid.h>

#include <cmath>
#include <fstream>
#include <map>
#include <string>

#include "ellipsoid_surface.h"
#include "tests.h"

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

int
main()
{
  LogInitializer log(6);
  const double   exact = geometry.wall_volume();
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
