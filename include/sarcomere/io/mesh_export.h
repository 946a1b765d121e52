// The scene's mesh as a VTU file (sarcomere --write-mesh FILE.vtu): the
// triangulation as used, with its boundary faces and the fields read from
// the scene, for other tools and as a template for field files
// (doc/inputs.md).
#ifndef sarcomere_io_mesh_export_h
#define sarcomere_io_mesh_export_h

#include <sarcomere/scene.h>

#include <string>

namespace sarcomere
{
  // Builds the mesh of `scene` (after Mesh/Global refinements) and writes
  // it to `file` as an ascii VTU: the vertices in the triangulation's order,
  // the active cells, then the boundary faces as 2D cells; cell data
  // material_id (-1 on faces) and boundary_id (-1 on volume cells); point
  // data fibres, sheets, depolarization_time and action_potential_duration
  // at the vertices (of per-cell fibres and sheets, those of one cell at the
  // vertex). Errors of the scene's fields name their entries. An existing
  // `file` is never replaced (the caller refuses one beforehand).
  void
  export_mesh(const Scene &scene, const std::string &file);
} // namespace sarcomere

#endif
