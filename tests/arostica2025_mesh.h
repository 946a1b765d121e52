// Shared by the tests of the 2025 elastodynamics benchmark: its tetrahedral
// mesh (meshes/arostica2025/, in m) read as a scene reads it, with the facet
// tags as boundary ids (1 endocardium, 2 epicardium, 3 base).
#ifndef sarcomere_tests_arostica2025_mesh_h
#define sarcomere_tests_arostica2025_mesh_h

#include <deal.II/base/parameter_handler.h>
#include <deal.II/grid/tria.h>

#include <sarcomere/mesh/mesh.h>

#include <string>

namespace
{
  // The mesh of the Mesh entries `entries` (Type = file), relative file
  // names resolved against `directory`.
  inline void
  read_mesh_file(const std::string        &entries,
                 const std::string        &directory,
                 dealii::Triangulation<3> &triangulation)
  {
    dealii::ParameterHandler prm;
    sarcomere::MeshParameters::declare_parameters(prm);
    prm.parse_input_from_string("subsection Mesh\n set Type = file\n" +
                                entries + "end\n");
    sarcomere::MeshParameters parameters;
    parameters.parse_parameters(prm, directory);
    sarcomere::make_mesh(parameters, triangulation);
  }

  inline void
  read_arostica2025_mesh(dealii::Triangulation<3> &triangulation)
  {
    read_mesh_file(" set File name = ellipsoid_0.005.xdmf\n"
                   " set Boundary id array = f\n",
                   std::string(SARCOMERE_SOURCE_DIR) + "/meshes/arostica2025",
                   triangulation);
  }
} // namespace

#endif
