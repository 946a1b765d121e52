#include <deal.II/base/exceptions.h>

#include <deal.II/base/tensor.h>
#include <deal.II/grid/grid_in.h>
#include <deal.II/grid/grid_tools.h>

#include <sarcomere/io/field_file.h>
#include <sarcomere/mesh/mesh_files.h>
#include <sarcomere/utilities/input.h>
#include <sarcomere/utilities/input_files.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>
#include <utility>
#include <vector>

namespace sarcomere
{
  namespace
  {
    // A sanity check of a Gmsh file before deal.II's reader sees it: the
    // format header, and node and element counts that are integers the file
    // can hold (a corrupt count would make the reader allocate without
    // bound). Throws a message naming the file.
    void
    check_msh_file(const std::string &file)
    {
      std::ifstream in(file);
      const auto    fail = [&](const std::string &what) {
        AssertThrow(false,
                    ExcMessage("The mesh file " + file +
                               " (Mesh/File name) is not a valid "
                                  "ASCII Gmsh file: " +
                               what + "."));
      };
      in.seekg(0, std::ios::end);
      const double size = in.tellg();
      in.seekg(0);
      std::string line;
      std::getline(in, line);
      if (Utilities::trim(line) != "$MeshFormat")
        fail("it does not start with $MeshFormat");
      double version = 0;
      int    binary  = -1;
      in >> version >> binary;
      if (!in || (version != 2.2 && !(version >= 4 && version < 5)))
        fail("unsupported format version (2.2 and 4.x are read)");
      if (binary != 0)
        fail("binary files are not supported, write ASCII");
      // Reads on to the line `marker`; false at the end of the file.
      const auto skip_to = [&](const std::string &marker) {
        while (std::getline(in, line))
          if (Utilities::trim(line) == marker)
            return true;
        return false;
      };
      for (const std::string section : {"$Nodes", "$Elements"})
        {
          in.clear();
          in.seekg(0);
          if (!skip_to(section))
            fail("it has no " + section + " section");
          std::getline(in, line);
          std::istringstream counts(line);
          std::vector<long>  numbers;
          std::string        word;
          while (counts >> word)
            {
              std::size_t used  = 0;
              long        value = -1;
              try
                {
                  value = std::stol(word, &used);
                }
              catch (...)
                {}
              if (used != word.size() || value < 0 || value > size)
                fail("the " + section + " header '" + Utilities::trim(line) +
                     "' is not a list of counts");
              numbers.push_back(value);
            }
          if (numbers.size() != (version < 3 ? 1u : 4u))
            fail("the " + section + " header '" + Utilities::trim(line) +
                 "' is malformed");
          const std::string end = "$End" + section.substr(1);
          if (!skip_to(end))
            fail("the " + section + " section is not closed by " + end);
        }
    }
  } // namespace

  void
  read_mesh_file(const MeshParameters &parameters,
                 Triangulation<3>     &triangulation)
  {
    const FieldFile file =
      read_field_file(parameters.file_name, "Mesh/File name");
    const std::string named =
      "The mesh file " + parameters.file_name + " (Mesh/File name)";
    const auto integer_array = [&](const std::string &name,
                                   const std::string &entry) {
      const FieldArray *array = file.cell_array(name);
      if (array != nullptr)
        {
          AssertThrow(array->n_components == 1,
                      ExcMessage(named + ": its array '" + name + "' (" +
                                 entry + ") has " +
                                 std::to_string(array->n_components) +
                                 " components, 1 is needed."));
          for (std::size_t i = 0; i < array->values.size(); ++i)
            {
              const double v = array->values[i];
              AssertThrow(v == std::floor(v) && v >= -1 && v < 255,
                          ExcMessage(named + ": its array '" + name + "' (" +
                                     entry + ") holds " + std::to_string(v) +
                                     " at " + file.cell_name(i) +
                                     ", not an id from 0 to 254 (or -1)."));
            }
        }
      return array;
    };
    const FieldArray *boundary_ids =
      integer_array(parameters.boundary_id_array, "Mesh/Boundary id array");
    const FieldArray *material_ids =
      integer_array(parameters.material_id_array, "Mesh/Material id array");

    // deal.II numbers the vertices of hexahedra and quadrilaterals
    // lexicographically, VTK and XDMF around the faces.
    const unsigned int       hex[8]  = {0, 1, 3, 2, 4, 5, 7, 6};
    const unsigned int       quad[4] = {0, 1, 3, 2};
    std::vector<CellData<3>> cells;
    SubCellData              faces;
    bool                     hexahedra = false, tetrahedra = false;
    // Only boundary faces take boundary ids: a tagged face between two
    // volume cells is an error. The interior facets FEniCS lists carry its
    // unmarked values: the largest unsigned integer (read as -1, no tag) or
    // 0 (a facet function over all facets); these are passed over.
    const std::vector<unsigned int> neighbours = boundary_ids != nullptr ?
                                                   volume_cells_at_faces(file) :
                                                   std::vector<unsigned int>();
    std::map<std::vector<unsigned int>, std::size_t> tagged_faces;
    for (std::size_t c = 0; c < file.cells.size(); ++c)
      {
        const auto        &points  = file.cells[c];
        const unsigned int corners = volume_cell_corners(file.cell_types[c]);
        if (corners > 0)
          {
            CellData<3> cell(corners);
            for (unsigned int v = 0; v < corners; ++v)
              cell.vertices[v] = points[corners == 8 ? hex[v] : v];
            // deal.II needs positively oriented tetrahedra; FEniCS orders
            // the corners of a cell by their numbers, which leaves about
            // half of them negative. Two corners swapped reverse it.
            if (corners == 4)
              {
                const auto  &x = file.points;
                const auto  &p = cell.vertices;
                const double volume =
                  (x[p[1]] - x[p[0]]) *
                  cross_product_3d(x[p[2]] - x[p[0]], x[p[3]] - x[p[0]]);
                if (volume < 0)
                  std::swap(cell.vertices[1], cell.vertices[2]);
              }
            cell.material_id = material_ids != nullptr ?
                                 static_cast<types::material_id>(
                                   std::max(0., material_ids->values[c])) :
                                 0;
            cells.push_back(cell);
            (corners == 8 ? hexahedra : tetrahedra) = true;
          }
        else if ((file.cell_types[c] == 9 || file.cell_types[c] == 5) &&
                 boundary_ids != nullptr && boundary_ids->values[c] >= 0)
          {
            if (neighbours[c] != 1 && boundary_ids->values[c] == 0)
              continue;
            AssertThrow(
              neighbours[c] == 1,
              ExcMessage(
                named + ": " + file.cell_name(c) + " has the boundary id " +
                std::to_string(static_cast<int>(boundary_ids->values[c])) +
                " (Mesh/Boundary id array '" + parameters.boundary_id_array +
                "'), but it is an interior face of the "
                "mesh; only boundary faces take boundary "
                "ids."));
            const unsigned int n = file.cell_types[c] == 9 ? 4 : 3;
            // A face listed twice must carry one id.
            std::vector<unsigned int> corners(points.begin(),
                                              points.begin() + n);
            std::sort(corners.begin(), corners.end());
            const auto [listed, is_new] = tagged_faces.emplace(corners, c);
            AssertThrow(
              is_new ||
                boundary_ids->values[listed->second] == boundary_ids->values[c],
              ExcMessage(
                named + ": " + file.cell_name(listed->second) + " and " +
                file.cell_name(c) +
                " are the same face with the boundary ids " +
                std::to_string(
                  static_cast<int>(boundary_ids->values[listed->second])) +
                " and " +
                std::to_string(static_cast<int>(boundary_ids->values[c])) +
                " (Mesh/Boundary id array '" + parameters.boundary_id_array +
                "'): a face takes one boundary id."));
            if (!is_new)
              continue;
            CellData<2> face(n);
            for (unsigned int v = 0; v < n; ++v)
              face.vertices[v] = points[n == 4 ? quad[v] : v];
            face.boundary_id =
              static_cast<types::boundary_id>(boundary_ids->values[c]);
            faces.boundary_quads.push_back(face);
          }
      }
    AssertThrow(!cells.empty(),
                ExcMessage(named + " holds no volume cells (tetrahedra or "
                                   "hexahedra)."));
    AssertThrow(!(hexahedra && tetrahedra),
                ExcMessage(named + " mixes hexahedra and tetrahedra, which "
                                   "is not supported."));
    std::vector<Point<3>> vertices = file.points;
    GridTools::delete_unused_vertices(vertices, cells, faces);
    if (hexahedra)
      {
        // A cell listed in mirrored order (negative volume) is reoriented,
        // as deal.II's Gmsh reader does (and as tetrahedra above); a
        // twisted one stays for the cell check to refuse (doc/inputs.md).
        try
          {
            GridTools::invert_all_negative_measure_cells(vertices, cells);
          }
        catch (const ExceptionBase &)
          {}
        GridTools::consistently_order_cells(cells);
      }
    try
      {
        triangulation.create_triangulation(vertices, cells, faces);
      }
    catch (const ExceptionBase &exc)
      {
        AssertThrow(false,
                    ExcMessage(named + " does not make a valid mesh: " +
                               error_message(exc)));
      }
  }

  void
  read_gmsh_file(const MeshParameters &parameters,
                 Triangulation<3>     &triangulation)
  {
    // A FIFO or a device would block the reader.
    require_regular_file(parameters.file_name, "Mesh/File name");
    std::ifstream in(parameters.file_name);
    AssertThrow(in.good(),
                ExcMessage("Cannot open the mesh file " + parameters.file_name +
                           " (Mesh/File name)."));
    check_msh_file(parameters.file_name);
    GridIn<3> grid_in(triangulation);
    try
      {
        grid_in.read_msh(in);
      }
    catch (const ExceptionBase &exc)
      {
        std::ostringstream info;
        exc.print_info(info);
        AssertThrow(false,
                    ExcMessage("Cannot read the Gmsh mesh file " +
                               parameters.file_name + ": " + info.str()));
      }
    AssertThrow(triangulation.n_active_cells() > 0,
                ExcMessage("The mesh file " + parameters.file_name +
                           " holds no volume cells."));
    AssertThrow(triangulation.all_reference_cells_are_hyper_cube() ||
                  triangulation.all_reference_cells_are_simplex(),
                ExcMessage("The mesh file " + parameters.file_name +
                           " mixes hexahedra and tetrahedra, which is not "
                           "supported."));
  }
} // namespace sarcomere
