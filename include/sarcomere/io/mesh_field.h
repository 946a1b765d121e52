// A named array of a .vtu or .xdmf file on the triangulation as used
// (doc/inputs.md): point data matched to the vertices by their coordinates,
// cell data to the active cells by their centroids (or, after Mesh/Global
// refinements, by the centroids of their coarse-cell ancestors).
#ifndef sarcomere_io_mesh_field_h
#define sarcomere_io_mesh_field_h

#include <deal.II/grid/tria.h>

#include <sarcomere/io/field_file.h>

#include <string>
#include <vector>

namespace sarcomere
{
  using namespace dealii;

  struct MeshField
  {
    bool per_cell = false; // else per vertex
    // n_components numbers per vertex (Triangulation::n_vertices(), unused
    // vertices 0) or per active cell, in the triangulation's order.
    std::vector<double> values;
  };

  // The array `array` (the value of the entry `array_entry`) of the file
  // `file` (the value of `file_entry`), with `n_components` components, on
  // `triangulation`. Point data if the file has point data of that name,
  // else cell data (refused unless `cell_data_allowed`). Errors name the
  // file, the entries and what is wrong: no such array (the message lists
  // those there are), the wrong number of components, a value that is not
  // finite (with its index in the file), a vertex or cell of the mesh with
  // no point or cell of the file within a tolerance of 1e-3 times the
  // smallest vertex distance of the mesh.
  MeshField
  read_mesh_field(const std::string      &file,
                  const std::string      &file_entry,
                  const std::string      &array,
                  const std::string      &array_entry,
                  const unsigned int      n_components,
                  const Triangulation<3> &triangulation,
                  const bool              cell_data_allowed);
} // namespace sarcomere

#endif
