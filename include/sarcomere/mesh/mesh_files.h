// The mesh file readers of make_mesh(): .vtu and .xdmf files (Mesh/Type =
// file) and ASCII Gmsh files (Mesh/Type = gmsh). Their errors name the file
// and Mesh/File name.
#ifndef sarcomere_mesh_mesh_files_h
#define sarcomere_mesh_mesh_files_h

#include <deal.II/grid/tria.h>

#include <sarcomere/mesh/mesh.h>

namespace sarcomere
{
  // The volume cells (hexahedra or tetrahedra, not mixed) of the .vtu or
  // .xdmf file parameters.file_name, with boundary ids from the Boundary id
  // array of its faces and material ids from the Material id array of its
  // volume cells (doc/inputs.md).
  void
  read_mesh_file(const MeshParameters &parameters,
                 Triangulation<3>     &triangulation);

  // The ASCII Gmsh file (2.2 or 4.x) parameters.file_name, checked before
  // deal.II's reader sees it (format header, node and element counts):
  // physical surface tags become boundary ids. At least one volume cell,
  // hexahedra or tetrahedra but not both.
  void
  read_gmsh_file(const MeshParameters &parameters,
                 Triangulation<3>     &triangulation);
} // namespace sarcomere

#endif
