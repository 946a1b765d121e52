#include <deal.II/base/exceptions.h>

#include <sarcomere/io/field_file.h>
#include <sarcomere/io/point_finder.h>
#include <sarcomere/utilities/input_files.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <map>

namespace sarcomere
{
  namespace
  {
    const FieldArray *
    find(const std::vector<FieldArray> &arrays, const std::string &name)
    {
      for (const FieldArray &array : arrays)
        if (array.name == name)
          return &array;
      return nullptr;
    }

    // The corners of the faces of tetrahedra and hexahedra (VTK's order).
    const std::vector<std::vector<unsigned int>> tetrahedron_faces =
      {{0, 1, 2}, {0, 1, 3}, {1, 2, 3}, {0, 2, 3}};
    const std::vector<std::vector<unsigned int>> hexahedron_faces = {
      {0, 1, 2, 3},
      {4, 5, 6, 7},
      {0, 1, 5, 4},
      {1, 2, 6, 5},
      {2, 3, 7, 6},
      {3, 0, 4, 7}};

    // The corners `local` of `cell`, sorted: the same for any order.
    std::vector<unsigned int>
    corner_set(const std::vector<unsigned int> &cell,
               const std::vector<unsigned int> &local)
    {
      std::vector<unsigned int> corners;
      for (const unsigned int v : local)
        corners.push_back(cell[v]);
      std::sort(corners.begin(), corners.end());
      return corners;
    }

    std::vector<unsigned int>
    first_corners(const std::vector<unsigned int> &cell, const unsigned int n)
    {
      std::vector<unsigned int> local(n);
      for (unsigned int v = 0; v < n; ++v)
        local[v] = v;
      return corner_set(cell, local);
    }

    // The checks and the merge of coincident points of read_field_file().
    void
    check_points_and_cells(FieldFile &field, const std::string &format)
    {
      const auto fail = [&](const std::string &what) {
        fail_reading(format, field.file_name, what);
      };
      // Cells of the types the program uses, with their number of points.
      const std::map<unsigned int, std::size_t> n_points_of = {
        {5, 3}, {9, 4}, {10, 4}, {12, 8}, {24, 10}, {25, 20}, {29, 27}};
      for (std::size_t c = 0; c < field.cells.size(); ++c)
        {
          const unsigned int type = field.cell_types[c];
          const std::size_t  n    = field.cells[c].size();
          if (vtk_cell_dimension(type) == 3 && volume_cell_corners(type) == 0)
            fail("cell " + std::to_string(c) + " has the VTK type " +
                 std::to_string(type) +
                 ", a volume cell that cannot be used: volume cells must be "
                 "tetrahedra (types 10, 24) or hexahedra (12, 25, 29)");
          if (n_points_of.count(type) > 0 && n != n_points_of.at(type))
            fail("cell " + std::to_string(c) + " of VTK type " +
                 std::to_string(type) + " has " + std::to_string(n) +
                 " points, not " + std::to_string(n_points_of.at(type)));
        }
      double largest = 0;
      for (std::size_t i = 0; i < field.points.size(); ++i)
        for (unsigned int d = 0; d < 3; ++d)
          {
            if (!std::isfinite(field.points[i][d]))
              fail("point " + std::to_string(i) +
                   " (counted from 0) has a coordinate that is not finite");
            largest = std::max(largest, std::abs(field.points[i][d]));
          }

      // Coincident points are one point to the cells: a mesh written as
      // loose cells (each with points of its own) is connected.
      double shortest = std::numeric_limits<double>::infinity();
      for (std::size_t c = 0; c < field.cells.size(); ++c)
        {
          const unsigned int n = volume_cell_corners(field.cell_types[c]);
          for (unsigned int a = 0; a < n; ++a)
            for (unsigned int b = a + 1; b < n; ++b)
              {
                const double d = field.points[field.cells[c][a]].distance(
                  field.points[field.cells[c][b]]);
                if (d > 0)
                  shortest = std::min(shortest, d);
              }
        }
      if (std::isfinite(shortest))
        {
          const PointFinder         finder(field.points,
                                   std::max(1e-6 * shortest, 1e-14 * largest));
          std::vector<unsigned int> first(field.points.size());
          for (unsigned int i = 0; i < field.points.size(); ++i)
            first[i] = finder.find_all(field.points[i]).front();
          for (auto &cell : field.cells)
            for (unsigned int &p : cell)
              p = first[p];
        }

      // Volume cells on distinct corners, faces that are faces of them.
      std::map<std::vector<unsigned int>, std::size_t> volume_cells;
      for (std::size_t c = 0; c < field.cells.size(); ++c)
        if (const unsigned int n = volume_cell_corners(field.cell_types[c]))
          {
            const auto [at, is_new] =
              volume_cells.emplace(first_corners(field.cells[c], n), c);
            if (!is_new)
              fail("the volume cells " + std::to_string(at->second) + " and " +
                   std::to_string(c) +
                   " (counted from 0) have the same corners");
          }
      if (volume_cells.empty())
        return;
      const std::vector<unsigned int> neighbours = volume_cells_at_faces(field);
      for (std::size_t c = 0; c < field.cells.size(); ++c)
        if ((field.cell_types[c] == 5 || field.cell_types[c] == 9) &&
            neighbours[c] == 0)
          fail(field.cell_name(c) +
               " is no face of a volume cell; boundary faces must be faces of "
               "the mesh");
    }
  } // namespace

  std::string
  FieldFile::cell_name(const std::size_t c) const
  {
    const unsigned int type = cell_types[c];
    const std::string  what = type == 5 ? "the triangle" :
                              type == 9 ? "the quadrilateral" :
                              volume_cell_corners(type) > 0 ? "the volume cell" :
                                                              "the cell";
    for (auto grid = facet_grids.rbegin(); grid != facet_grids.rend(); ++grid)
      if (c >= grid->first_cell)
        return what + " " + std::to_string(c - grid->first_cell) +
               " (counted from 0) of the facet grid '" + grid->name + "'";
    return what + " " + std::to_string(c) + " (counted from 0 among the cells)";
  }

  std::vector<unsigned int>
  volume_cells_at_faces(const FieldFile &file)
  {
    std::map<std::vector<unsigned int>, unsigned int> faces;
    for (std::size_t c = 0; c < file.cells.size(); ++c)
      if (const unsigned int n = volume_cell_corners(file.cell_types[c]))
        for (const auto &face : n == 4 ? tetrahedron_faces : hexahedron_faces)
          ++faces[corner_set(file.cells[c], face)];
    std::vector<unsigned int> result(file.cells.size(), 0);
    for (std::size_t c = 0; c < file.cells.size(); ++c)
      if (file.cell_types[c] == 5 || file.cell_types[c] == 9)
        {
          const auto at =
            faces.find(first_corners(file.cells[c], file.cells[c].size()));
          if (at != faces.end())
            result[c] = at->second;
        }
    return result;
  }

  void
  fail_reading(const std::string &format,
               const std::string &file,
               const std::string &what)
  {
    AssertThrow(false,
                ExcMessage("Cannot read the " + format + " file " + file +
                           ": " + what + "."));
    std::abort();
  }

  const FieldArray *
  FieldFile::point_array(const std::string &name) const
  {
    return find(point_data, name);
  }

  const FieldArray *
  FieldFile::cell_array(const std::string &name) const
  {
    return find(cell_data, name);
  }

  std::string
  FieldFile::array_names() const
  {
    const auto list = [](const std::vector<FieldArray> &arrays) {
      std::string names;
      for (const FieldArray &array : arrays)
        names += (names.empty() ? "" : ", ") + array.name + " (" +
                 std::to_string(array.n_components) + ")";
      return names.empty() ? std::string("none") : names;
    };
    return "point data: " + list(point_data) +
           "; cell data: " + list(cell_data);
  }

  unsigned int
  volume_cell_corners(const unsigned int type)
  {
    switch (type)
      {
        case 10: // tetrahedron
        case 24: // quadratic tetrahedron
          return 4;
        case 12: // hexahedron
        case 25: // quadratic (serendipity) hexahedron
        case 29: // triquadratic hexahedron
          return 8;
        default:
          return 0;
      }
  }

  int
  vtk_cell_dimension(const unsigned int type)
  {
    static const std::map<int, std::vector<unsigned int>> types = {
      {0, {0, 1, 2}},
      {1, {3, 4, 21, 35, 51, 60, 68, 75}},
      {2, {5,  6,  7,  8,  9,  22, 23, 28, 30, 34, 36,
           52, 53, 54, 61, 62, 63, 69, 70, 76, 77}},
      {3, {10, 11, 12, 13, 14, 15, 16, 24, 25, 26, 27, 29, 31, 32, 33, 37,
           41, 42, 55, 56, 64, 65, 66, 67, 71, 72, 73, 74, 78, 79, 80, 81}}};
    for (const auto &[dimension, list] : types)
      if (std::find(list.begin(), list.end(), type) != list.end())
        return dimension;
    return -1;
  }

  bool
  is_field_file(const std::string &file)
  {
    const std::string e = file_extension(file);
    return e == ".vtu" || e == ".xdmf" || e == ".xmf";
  }

  FieldFile
  read_field_file(const std::string &file, const std::string &entry)
  {
    AssertThrow(is_field_file(file),
                ExcMessage(file + " is neither a .vtu nor an .xdmf file."));
    require_regular_file(file, entry);
    const bool vtu    = file_extension(file) == ".vtu";
    FieldFile  result = vtu ? read_vtu(file) : read_xdmf(file);
    result.file_name  = file;
    check_points_and_cells(result, vtu ? "VTU" : "XDMF");
    return result;
  }
} // namespace sarcomere
