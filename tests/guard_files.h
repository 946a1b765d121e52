// The files the guard tests write: VTU meshes of given points and cells,
// the two-hexahedra box of their scene (also with loose cells), XDMF meshes
// with inline or HDF5 data, HDF5 datasets and deep XML nests.
#ifndef sarcomere_tests_guard_files_h
#define sarcomere_tests_guard_files_h

#include <array>
#include <sstream>
#include <string>
#include <vector>

#include <hdf5.h>

namespace
{
  // A VTU of `points` and `cells` (VTK type, point indices) with the cell
  // data boundary_id (-1 on volume cells) and the point data `fibres` if
  // given.
  struct Cell
  {
    std::string               type;
    std::vector<unsigned int> points;
    int                       boundary_id = -1;
  };

  std::string
  vtu(const std::vector<std::array<double, 3>> &points,
      const std::vector<Cell>                  &cells,
      const std::vector<std::array<double, 3>> &fibres = {})
  {
    std::ostringstream out;
    out << "<?xml version=\"1.0\"?>\n<VTKFile type=\"UnstructuredGrid\">\n"
        << "<UnstructuredGrid><Piece NumberOfPoints=\"" << points.size()
        << "\" NumberOfCells=\"" << cells.size() << "\">\n"
        << "<Points><DataArray type=\"Float64\" NumberOfComponents=\"3\" "
           "format=\"ascii\">\n";
    for (const auto &p : points)
      out << p[0] << ' ' << p[1] << ' ' << p[2] << '\n';
    out << "</DataArray></Points>\n<Cells>\n<DataArray type=\"Int64\" "
           "Name=\"connectivity\" format=\"ascii\">\n";
    std::string offsets, types, ids;
    std::size_t offset = 0;
    for (const Cell &c : cells)
      {
        for (const unsigned int p : c.points)
          out << p << ' ';
        out << '\n';
        offset += c.points.size();
        offsets += std::to_string(offset) + ' ';
        types += c.type + ' ';
        ids += std::to_string(c.boundary_id) + ' ';
      }
    out << "</DataArray>\n<DataArray type=\"Int64\" Name=\"offsets\" "
           "format=\"ascii\">"
        << offsets
        << "</DataArray>\n<DataArray type=\"Float64\" Name=\"types\" "
           "format=\"ascii\">"
        << types << "</DataArray>\n</Cells>\n<CellData><DataArray "
        << "type=\"Int32\" Name=\"boundary_id\" format=\"ascii\">" << ids
        << "</DataArray></CellData>\n";
    if (!fibres.empty())
      {
        out << "<PointData><DataArray type=\"Float64\" Name=\"fibres\" "
               "NumberOfComponents=\"3\" format=\"ascii\">\n";
        for (const auto &f : fibres)
          out << f[0] << ' ' << f[1] << ' ' << f[2] << '\n';
        out << "</DataArray></PointData>\n";
      }
    out << "</Piece></UnstructuredGrid></VTKFile>\n";
    return out.str();
  }

  // The box of good_scene, [0, 1]^3 as two hexahedra, with its boundary
  // faces and their ids (those of the generated box: 2d on x_d = 0, 2d + 1
  // on x_d = 1). With `loose`, each hexahedron has points of its own
  // (coincident with those of the other). Sets box_points.
  std::vector<std::array<double, 3>> box_points;
  std::vector<Cell>
  box_cells(const bool loose, const std::string &second_type = "12")
  {
    box_points.clear();
    const auto point = [&](const std::array<double, 3> &x) -> unsigned int {
      if (!loose)
        for (unsigned int p = 0; p < box_points.size(); ++p)
          if (box_points[p] == x)
            return p;
      box_points.push_back(x);
      return box_points.size() - 1;
    };
    const unsigned int faces[6][4] = {{0, 3, 7, 4},
                                      {1, 2, 6, 5},
                                      {0, 1, 5, 4},
                                      {3, 2, 6, 7},
                                      {0, 1, 2, 3},
                                      {4, 5, 6, 7}};
    std::vector<Cell>  cells;
    for (unsigned int h = 0; h < 2; ++h)
      {
        std::vector<unsigned int> v;
        for (unsigned int k = 0; k < 2; ++k)
          for (const auto &[i, j] :
               {std::pair<unsigned int, unsigned int>{0, 0},
                {1, 0},
                {1, 1},
                {0, 1}})
            v.push_back(point({{0.5 * (h + i), double(j), double(k)}}));
        cells.push_back({h == 0 ? "12" : second_type, v});
        for (unsigned int f = 0; f < 6; ++f)
          {
            const unsigned int d        = f / 2;
            const double       x        = box_points[v[faces[f][0]]][d];
            bool               boundary = x == 0 || x == 1;
            for (const unsigned int corner : faces[f])
              boundary = boundary && box_points[v[corner]][d] == x;
            if (boundary)
              cells.push_back({"9",
                               {v[faces[f][0]],
                                v[faces[f][1]],
                                v[faces[f][2]],
                                v[faces[f][3]]},
                               int(2 * d + (x == 1))});
          }
      }
    return cells;
  }

  const std::string mesh_file = "--set Mesh/Type=file --set \"Mesh/File name=";

  // An XDMF mesh of `points` (Dimensions `geometry`, inline XML or the HDF5
  // dataset `h5`) and hexahedra `topology` (8 numbers per cell).
  std::string
  xdmf(const std::string &geometry_dimensions,
       const std::string &geometry,
       const std::string &topology_dimensions,
       const std::string &topology,
       const bool         hdf5 = false)
  {
    return "<?xml version=\"1.0\"?>\n<Xdmf Version=\"3.0\"><Domain>\n"
           "<Grid Name=\"mesh\"><Topology TopologyType=\"Hexahedron\">"
           "<DataItem Dimensions=\"" +
           topology_dimensions + "\" Format=\"XML\">" + topology +
           "</DataItem></Topology>\n<Geometry GeometryType=\"XYZ\">"
           "<DataItem Dimensions=\"" +
           geometry_dimensions + "\" Format=\"" + (hdf5 ? "HDF" : "XML") +
           "\">" + geometry +
           "</DataItem></Geometry>\n</Grid></Domain></Xdmf>\n";
  }

  // Writes the numbers `values` of shape `dims` to the dataset `name` of
  // the new HDF5 file `file`.
  void
  write_h5(const std::string          &file,
           const std::string          &name,
           const std::vector<hsize_t> &dims,
           const std::vector<double>  &values)
  {
    const hid_t h5 =
      H5Fcreate(file.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
    const hid_t space = H5Screate_simple(dims.size(), dims.data(), nullptr);
    const hid_t data  = H5Dcreate2(h5,
                                  name.c_str(),
                                  H5T_NATIVE_DOUBLE,
                                  space,
                                  H5P_DEFAULT,
                                  H5P_DEFAULT,
                                  H5P_DEFAULT);
    H5Dwrite(
      data, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data());
    H5Dclose(data);
    H5Sclose(space);
    H5Fclose(h5);
  }

  // A deep nest of `open` ... `close`.
  std::string
  nest(const std::string &open, const std::string &close, const unsigned n)
  {
    std::string text;
    for (unsigned int i = 0; i < n; ++i)
      text += open;
    for (unsigned int i = 0; i < n; ++i)
      text += close;
    return text;
  }
} // namespace

#endif
