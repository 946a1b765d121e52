// The validity of a mesh's cells: a positive Jacobian determinant of the
// linear map of every cell.
#ifndef sarcomere_mesh_cell_check_h
#define sarcomere_mesh_cell_check_h

#include <deal.II/grid/tria.h>

#include <string>

namespace sarcomere
{
  using namespace dealii;

  // Refuses a cell whose linear (Q1 or P1) map has a Jacobian determinant
  // that is not positive at one of its vertices, Gauss points or its
  // centre: the cell is inverted, twisted (a hexahedron with vertices out
  // of order) or degenerate, and a solve on it is meaningless. `source`
  // names the file or entry the cells come from, `numbering` how to find
  // the cell there (e.g. " (active cells counted from 0)"). Mixed meshes
  // are not checked (they are refused by the readers).
  void
  check_cells(const Triangulation<3> &triangulation,
              const std::string      &source,
              const std::string      &numbering);
} // namespace sarcomere

#endif
