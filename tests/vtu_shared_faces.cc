// The VTU file of a curved mesh has no cracks: on a coarse truncated
// ellipsoid with a middle layer of interior cells, Q2, the written
// Lagrange hexahedra (VTK type 72, 27 points per cell, each cell with its
// own copies of its points) of every shared edge and face agree: the
// mid-edge and face-centre points of the cells that share them coincide.
// If only the boundary cells were curved (deal.II's default for
// DataOut::build_patches), the interior cells would be written with
// straight edges and flat faces and would not fit their curved neighbours:
// then 32 of the 148 shared faces of this mesh differ, by up to 2.7 h. With
// one or two cells through the wall every cell has a boundary face, so
// three are needed for the test to see the difference.
//
// The file is read back by tests/vtu_reader.h; the points are Float32, and
// connectivity maps each cell's 27 VTK nodes to them. The ordering of the
// nodes is checked against the mapping of the mesh.
#include <sarcomere/scene.h>
#include <sarcomere/solver/solid.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>

#include "tests.h"
#include "vtu_reader.h"

using namespace sarcomere;

namespace
{
  // VTK's Lagrange hexahedron: the corners of its 12 edges and 6 faces, in
  // the order of the edge points (8-19) and face points (20-25).
  const std::array<std::array<unsigned int, 2>, 12> edges = {{{{0, 1}},
                                                              {{1, 2}},
                                                              {{3, 2}},
                                                              {{0, 3}},
                                                              {{4, 5}},
                                                              {{5, 6}},
                                                              {{7, 6}},
                                                              {{4, 7}},
                                                              {{0, 4}},
                                                              {{1, 5}},
                                                              {{3, 7}},
                                                              {{2, 6}}}};
  const std::array<std::array<unsigned int, 4>, 6>  faces = {{{{0, 3, 7, 4}},
                                                              {{1, 2, 6, 5}},
                                                              {{0, 1, 5, 4}},
                                                              {{3, 2, 6, 7}},
                                                              {{0, 1, 2, 3}},
                                                              {{4, 5, 6, 7}}}};

  // Identifies points that agree up to `tolerance` (looking in the
  // neighbouring boxes of the rounding too).
  class PointIds
  {
  public:
    explicit PointIds(const double tolerance)
      : tolerance(tolerance)
    {}

    unsigned int
    id(const Point<3> &x)
    {
      std::array<long, 3> key;
      for (unsigned int d = 0; d < 3; ++d)
        key[d] = std::lround(x[d] / tolerance);
      for (long i = -1; i <= 1; ++i)
        for (long j = -1; j <= 1; ++j)
          for (long k = -1; k <= 1; ++k)
            {
              const auto found =
                ids.find({{key[0] + i, key[1] + j, key[2] + k}});
              if (found != ids.end() &&
                  found->second.first.distance(x) < tolerance)
                return found->second.second;
            }
      const unsigned int new_id = ids.size();
      ids[key]                  = {x, new_id};
      return new_id;
    }

  private:
    const double                                                     tolerance;
    std::map<std::array<long, 3>, std::pair<Point<3>, unsigned int>> ids;
  };

  struct Check
  {
    unsigned int n_shared = 0, n_mismatched = 0;
    double       max_gap = 0;
  };

  // Compares the points of the cells that share an edge or face.
  template <typename Key>
  Check
  compare(const std::map<Key, std::vector<Point<3>>> &points,
          const double                                tolerance)
  {
    Check check;
    for (const auto &[key, list] : points)
      if (list.size() > 1)
        {
          ++check.n_shared;
          double gap = 0;
          for (const Point<3> &x : list)
            gap = std::max(gap, x.distance(list[0]));
          check.max_gap = std::max(check.max_gap, gap);
          if (gap >= tolerance)
            ++check.n_mismatched;
        }
    return check;
  }
} // namespace

int
main()
{
  LogInitializer log(3);
  // Three layers through the wall: the middle one has no boundary face.
  write_file(
    "scene.prm",
    "subsection Mesh\n set Type = truncated ellipsoid\n"
    " set Ellipsoid transmural cells = 3\n"
    " set Ellipsoid surface refinements = 1\nend\n"
    "subsection Finite element\n set Polynomial degree = 2\nend\n"
    "subsection Materials\n set Passive law = Guccione\n"
    " set Incompressibility = exact\nend\n"
    "subsection Fibres\n set Source = ellipsoid helix\nend\n"
    "subsection Active law\n set Type = prescribed tension\n"
    " subsection prescribed tension\n  set Tension = 60 * t\n end\nend\n"
    "subsection Boundary conditions\n set Dirichlet = 0: xyz\n"
    " set Pressure boundary ids = 1\n set Pressure = 15 * t\nend\n"
    "subsection Time\n set End time = 0.02\n set Time step = 0.01\nend\n"
    "subsection Output\n set Directory = vtu\n set Write VTU = true\n"
    " set Print timing = false\nend\n");
  std::filesystem::remove_all("vtu");
  Scene scene;
  scene.read("scene.prm", {});
  Solid solid(scene);
  solid.setup();
  solid.run();
  deallog << "cells "
          << solid.get_discretisation().triangulation.n_active_cells()
          << ", t = " << solid.get_time() << std::endl;

  const std::string file = read_file("vtu/solution-00002.vtu");
  AssertThrow(!file.empty(),
              ExcMessage("vtu/solution-00002.vtu was not written"));
  const auto        piece = file.find("<Piece");
  const std::string piece_tag =
    file.substr(piece, file.find('>', piece) - piece);
  const unsigned int n_points =
    std::stoul(attribute(piece_tag, "NumberOfPoints"));
  const unsigned int n_cells =
    std::stoul(attribute(piece_tag, "NumberOfCells"));

  const std::vector<double> coordinates = read_data_array(file, "Points");
  const std::vector<double> connectivity =
    read_data_array(file, "connectivity");
  const std::vector<double> offsets = read_data_array(file, "offsets");
  const std::vector<double> types   = read_data_array(file, "types");
  AssertThrow(coordinates.size() == 3 * n_points && offsets.size() == n_cells &&
                types.size() == n_cells && connectivity.size() == 27 * n_cells,
              ExcMessage("unexpected sizes of the arrays"));
  bool lagrange_q2 = true;
  for (unsigned int c = 0; c < n_cells; ++c)
    lagrange_q2 = lagrange_q2 && types[c] == 72 && offsets[c] == 27 * (c + 1);
  deallog << "VTU: " << n_cells << " cells, " << n_points << " points, "
          << "Lagrange hexahedra with 27 points: "
          << (lagrange_q2 ? "yes" : "NO") << std::endl;

  std::vector<std::array<Point<3>, 27>> cells(n_cells);
  double                                h = std::numeric_limits<double>::max();
  for (unsigned int c = 0; c < n_cells; ++c)
    {
      for (unsigned int i = 0; i < 27; ++i)
        {
          const unsigned int p = connectivity[27 * c + i];
          cells[c][i]          = Point<3>(coordinates[3 * p],
                                 coordinates[3 * p + 1],
                                 coordinates[3 * p + 2]);
        }
      for (const auto &edge : edges)
        h = std::min(h, cells[c][edge[0]].distance(cells[c][edge[1]]));
    }

  // The ordering of the 27 points: in a cell of the mesh, the mapping at
  // the VTK Lagrange nodes of the unit cube (corners, then the edge
  // midpoints and face centres in the order above, then the centre) gives
  // the points of the written cell with the same corners, to the precision
  // of the file. This holds for every cell written with the mapping (with
  // only the boundary cells curved, for those only).
  PointIds                      ids(1e-4 * h);
  std::array<Point<3>, 27>      unit;
  const std::array<Point<3>, 8> unit_corners = {{Point<3>(0, 0, 0),
                                                 Point<3>(1, 0, 0),
                                                 Point<3>(1, 1, 0),
                                                 Point<3>(0, 1, 0),
                                                 Point<3>(0, 0, 1),
                                                 Point<3>(1, 0, 1),
                                                 Point<3>(1, 1, 1),
                                                 Point<3>(0, 1, 1)}};
  for (unsigned int v = 0; v < 8; ++v)
    unit[v] = unit_corners[v];
  for (unsigned int e = 0; e < 12; ++e)
    unit[8 + e] = 0.5 * (unit_corners[edges[e][0]] + unit_corners[edges[e][1]]);
  for (unsigned int f = 0; f < 6; ++f)
    for (const unsigned int v : faces[f])
      unit[20 + f] += 0.25 * unit_corners[v];
  unit[26] = Point<3>(0.5, 0.5, 0.5);

  const auto corner_key = [&](const std::array<Point<3>, 8> &corners) {
    std::array<unsigned int, 8> key;
    for (unsigned int v = 0; v < 8; ++v)
      key[v] = ids.id(corners[v]);
    std::sort(key.begin(), key.end());
    return key;
  };
  std::map<std::array<unsigned int, 8>, unsigned int> written_cell;
  for (unsigned int c = 0; c < n_cells; ++c)
    {
      std::array<Point<3>, 8> corners;
      std::copy(cells[c].begin(), cells[c].begin() + 8, corners.begin());
      written_cell[corner_key(corners)] = c;
    }
  const Mapping<3> &mapping       = solid.get_mapping();
  const auto       &triangulation = solid.get_discretisation().triangulation;
  unsigned int      n_found = 0, n_equal = 0, n_equal_at_boundary = 0,
               n_at_boundary = 0;
  double coordinate_scale    = 0;
  for (const double x : coordinates)
    coordinate_scale = std::max(coordinate_scale, std::abs(x));
  for (const auto &cell : triangulation.active_cell_iterators())
    {
      std::array<Point<3>, 27> mapped;
      for (unsigned int i = 0; i < 27; ++i)
        mapped[i] = mapping.transform_unit_to_real_cell(cell, unit[i]);
      std::array<Point<3>, 8> corners;
      std::copy(mapped.begin(), mapped.begin() + 8, corners.begin());
      const auto found = written_cell.find(corner_key(corners));
      if (found == written_cell.end())
        continue;
      ++n_found;
      double deviation = 0;
      for (unsigned int i = 0; i < 27; ++i)
        deviation =
          std::max(deviation, mapped[i].distance(cells[found->second][i]));
      // Float32 coordinates: about 6e-8 of the largest coordinate.
      const bool equal = deviation < 1e-6 * coordinate_scale;
      n_equal += equal;
      if (cell->at_boundary())
        {
          ++n_at_boundary;
          n_equal_at_boundary += equal;
        }
    }
  deallog << "written cells found in the mesh by their corners: " << n_found
          << " of " << triangulation.n_active_cells() << std::endl;
  deallog << "written points = mapping at the VTK Lagrange nodes: " << n_equal
          << " cells, of them at the boundary " << n_equal_at_boundary << " of "
          << n_at_boundary
          << (n_equal_at_boundary == n_at_boundary && n_at_boundary > 0 ?
                "  (VTK ordering: yes)" :
                "  (VTK ordering: NO)")
          << std::endl;

  // Shared edges and faces, by their corners.
  std::map<std::array<unsigned int, 2>, std::vector<Point<3>>> edge_points;
  std::map<std::array<unsigned int, 4>, std::vector<Point<3>>> face_points;
  for (const auto &cell : cells)
    {
      std::array<unsigned int, 8> corner;
      for (unsigned int v = 0; v < 8; ++v)
        corner[v] = ids.id(cell[v]);
      for (unsigned int e = 0; e < 12; ++e)
        {
          std::array<unsigned int, 2> key = {
            {corner[edges[e][0]], corner[edges[e][1]]}};
          std::sort(key.begin(), key.end());
          edge_points[key].push_back(cell[8 + e]);
        }
      for (unsigned int f = 0; f < 6; ++f)
        {
          std::array<unsigned int, 4> key;
          for (unsigned int v = 0; v < 4; ++v)
            key[v] = corner[faces[f][v]];
          std::sort(key.begin(), key.end());
          face_points[key].push_back(cell[20 + f]);
        }
    }
  const double tolerance = 1e-10 * h;
  const Check  edge      = compare(edge_points, tolerance);
  const Check  face      = compare(face_points, tolerance);
  deallog << "smallest edge of the mesh h = " << h << std::endl;
  deallog << "shared edges " << edge.n_shared << ", not matching "
          << edge.n_mismatched << ", largest gap / h " << edge.max_gap / h
          << std::endl;
  deallog << "shared faces " << face.n_shared << ", not matching "
          << face.n_mismatched << ", largest gap / h " << face.max_gap / h
          << std::endl;
  const double gap = std::max(edge.max_gap, face.max_gap);
  deallog << "largest gap / h = " << gap / h
          << (gap < tolerance ? "  (no cracks: yes)" : "  (no cracks: NO)")
          << std::endl;
}
