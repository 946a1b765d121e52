// Meshes and fields as cardiac tools write them (doc/inputs.md): VTK's XML
// unstructured grid (.vtu: ascii, inline base64 or appended raw/base64
// data, optionally zlib-compressed) and XDMF (.xdmf, .xmf) with its heavy
// data in HDF5 or inline XML. A file gives its points, its cells and named
// point-data and cell-data arrays of any number of components.
#ifndef sarcomere_io_field_file_h
#define sarcomere_io_field_file_h

#include <deal.II/base/point.h>

#include <string>
#include <vector>

namespace sarcomere
{
  using namespace dealii;

  // A named array: `n_components` numbers per point or per cell,
  // values[n_components * i + c].
  struct FieldArray
  {
    std::string         name;
    unsigned int        n_components = 1;
    std::vector<double> values;
  };

  struct FieldFile
  {
    std::string           file_name;
    std::vector<Point<3>> points;
    // VTK cell types (10 tetrahedron, 12 hexahedron, 5 triangle, 9
    // quadrilateral, ...) and their point indices in VTK's vertex order.
    std::vector<unsigned int>              cell_types;
    std::vector<std::vector<unsigned int>> cells;
    std::vector<FieldArray>                point_data; // one tuple per point
    std::vector<FieldArray>                cell_data;  // one tuple per cell

    // XDMF: the grids of faces (facet tags), whose triangles or
    // quadrilaterals follow the volume cells in `cells`: the grid's Name
    // and its first cell. Empty for a VTU file.
    struct FacetGrid
    {
      std::string name;
      std::size_t first_cell;
    };
    std::vector<FacetGrid> facet_grids;

    // Cell c for messages, e.g. "the triangle 12 (counted from 0 among the
    // cells)"; a cell of an XDMF facet grid is counted within its grid.
    std::string
    cell_name(const std::size_t c) const;

    // The array `name` of point_data or cell_data, nullptr if there is none.
    const FieldArray *
    point_array(const std::string &name) const;
    const FieldArray *
    cell_array(const std::string &name) const;

    // "point data: fibres (3), Td (1); cell data: material_id (1)".
    std::string
    array_names() const;
  };

  // The number of corner vertices of a volume cell of VTK type `type`
  // (tetrahedra and hexahedra, linear or quadratic: their corners come
  // first), 0 for any other cell.
  unsigned int
  volume_cell_corners(const unsigned int type);

  // For each cell of `file` that is a triangle or a quadrilateral: the
  // number of its volume cells of which it is a face (0: it is no face of
  // the mesh, 1: a boundary face, 2: an interior face); 0 for other cells.
  std::vector<unsigned int>
  volume_cells_at_faces(const FieldFile &file);

  // The dimension of cells of VTK type `type` (0 to 3), or -1 for a number
  // that is no VTK cell type.
  int
  vtk_cell_dimension(const unsigned int type);

  // Throws "Cannot read the FORMAT file FILE: WHAT." (FORMAT: VTU, XDMF).
  [[noreturn]] void
  fail_reading(const std::string &format,
               const std::string &file,
               const std::string &what);

  // Whether `file` names a .vtu or an .xdmf/.xmf file (by its extension).
  bool
  is_field_file(const std::string &file);

  // Reads a .vtu or .xdmf/.xmf file. Every error names the file and says
  // what is wrong: unreadable, not VTU or XDMF, truncated or malformed data,
  // an unsupported encoding, a missing HDF5 file or dataset, points that are
  // not finite, two volume cells on the same corners, a triangle or
  // quadrilateral that is no face of a volume cell. Coincident points
  // (within 1e-6 of the shortest distance between two corners of a volume
  // cell) are one point to the cells: the cells refer to the first of them;
  // `points` and the point data keep them all. `entry` names the entry
  // that gave the file, for the message of a path that is no regular file.
  FieldFile
  read_field_file(const std::string &file, const std::string &entry = "");

  FieldFile
  read_vtu(const std::string &file);

  FieldFile
  read_xdmf(const std::string &file);
} // namespace sarcomere

#endif
