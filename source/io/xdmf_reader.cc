// XDMF (.xdmf, .xmf) as dolfinx, cardiac-geometries and deal.II write it:
// a Grid with a Topology of volume cells and an XYZ Geometry, Attributes
// with Center = Node or Cell, DataItems with Format = HDF
// ("file.h5:/dataset", relative to the XDMF file) or XML (inline numbers).
// Attributes of grids without a Topology of their own (functions that
// xi:include the mesh, time series) count as the mesh's. The triangles or
// quadrilaterals of grids of facet tags (on the mesh's points) follow the
// volume cells, with their attributes as cell data.
#include <deal.II/base/exceptions.h>

#include <sarcomere/io/field_file.h>
#include <sarcomere/utilities/input_files.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <map>
#include <optional>
#include <sstream>

#include <boost/property_tree/ptree.hpp>
#include <boost/property_tree/xml_parser.hpp>
#include <hdf5.h>

namespace sarcomere
{
  namespace
  {
    using boost::property_tree::ptree;

    // XDMF topology types of volume cells: their VTK type and nodes.
    const std::map<std::string, std::pair<unsigned int, unsigned int>>
      volume_topologies = {{"Tetrahedron", {10, 4}},
                           {"Tetrahedron_10", {24, 10}},
                           {"Hexahedron", {12, 8}},
                           {"Hexahedron_20", {25, 20}},
                           {"Hexahedron_27", {29, 27}}};

    // XDMF topology types of faces (facet tags): their VTK type and nodes.
    const std::map<std::string, std::pair<unsigned int, unsigned int>>
      face_topologies = {{"Triangle", {5, 3}}, {"Quadrilateral", {9, 4}}};

    // HDF5 prints its errors to stderr unless told not to: silent while
    // this lives (the reader says what is wrong), as before afterwards.
    class SilenceHdf5
    {
    public:
      SilenceHdf5()
      {
        H5Eget_auto2(H5E_DEFAULT, &function, &data);
        H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
      }
      ~SilenceHdf5()
      {
        H5Eset_auto2(H5E_DEFAULT, function, data);
      }
      SilenceHdf5(const SilenceHdf5 &) = delete;
      SilenceHdf5 &
      operator=(const SilenceHdf5 &) = delete;

    private:
      H5E_auto2_t function = nullptr;
      void       *data     = nullptr;
    };

    // The product of `dimensions`, or nothing if it overflows.
    std::optional<std::size_t>
    product(const std::vector<std::size_t> &dimensions)
    {
      std::size_t n = 1;
      for (const std::size_t d : dimensions)
        if (d != 0 && n > std::numeric_limits<std::size_t>::max() / d)
          return std::nullopt;
        else
          n *= d;
      return n;
    }

    // Dimensions without those of extent 1 ("N 1" is "N").
    std::vector<std::size_t>
    without_ones(std::vector<std::size_t> dimensions)
    {
      dimensions.erase(std::remove(dimensions.begin(), dimensions.end(), 1),
                       dimensions.end());
      return dimensions;
    }

    std::string
    to_string(const std::vector<std::size_t> &dimensions)
    {
      std::string text;
      for (const std::size_t d : dimensions)
        text += (text.empty() ? "" : " ") + std::to_string(d);
      return text;
    }

    class XdmfReader
    {
    public:
      explicit XdmfReader(const std::string &file)
        : file(file)
        , directory(std::filesystem::path(file).parent_path())
      {}

      FieldFile
      read();

    private:
      [[noreturn]] void
      fail(const std::string &what) const
      {
        fail_reading("XDMF", file, what);
      }

      static std::string
      attribute(const ptree &node, const std::string &name)
      {
        return node.get<std::string>("<xmlattr>." + name, "");
      }

      // The numbers of the DataItem of `node` and its Dimensions; with
      // `unsigned_max`, the largest value of its unsigned integer type (-1
      // if its numbers are of another type).
      std::vector<double>
      data_item(const ptree              &node,
                const std::string        &what,
                std::vector<std::size_t> &dimensions,
                double                   *unsigned_max = nullptr) const;

      std::vector<double>
      read_hdf5(const std::string        &location,
                const std::string        &what,
                std::vector<std::size_t> &dimensions,
                double                   &unsigned_max) const;

      // The point indices of the Topology `topology` with `nodes` nodes per
      // cell, appended to `cells` as cells of VTK type `vtk_type`.
      void
      read_topology(const ptree       &topology,
                    const std::string &what,
                    const unsigned int vtk_type,
                    const unsigned int nodes,
                    FieldFile         &result) const;

      const std::string           file;
      const std::filesystem::path directory;
    };

    // The largest value of an unsigned integer type of `bytes` bytes.
    double
    largest_unsigned(const std::size_t bytes)
    {
      return std::ldexp(1., 8 * bytes) - 1.;
    }

    std::vector<double>
    XdmfReader::read_hdf5(const std::string        &location,
                          const std::string        &what,
                          std::vector<std::size_t> &dimensions,
                          double                   &unsigned_max) const
    {
      const auto colon = location.rfind(':');
      if (colon == std::string::npos || colon == 0)
        fail(what + ": the HDF DataItem '" + location +
             "' is not of the form file.h5:/dataset");
      std::filesystem::path h5 = location.substr(0, colon);
      if (h5.is_relative())
        h5 = directory / h5;
      const std::string dataset = location.substr(colon + 1);
      std::error_code   code;
      if (!std::filesystem::exists(h5, code))
        fail(what + ": the HDF5 file " + h5.string() + " does not exist");
      if (!std::filesystem::is_regular_file(h5, code))
        fail(what + ": the HDF5 file " + h5.string() +
             " is not a regular file (a FIFO, a directory or a device)");
      const SilenceHdf5 silence; // the errors are ours to say
      const std::size_t h5_size = std::filesystem::file_size(h5, code);
      const hid_t       h5_file =
        H5Fopen(h5.string().c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
      if (h5_file < 0)
        fail(what + ": " + h5.string() + " is not a readable HDF5 file");
      std::vector<double> values;
      std::string         problem;
      const hid_t data = H5Lexists(h5_file, dataset.c_str(), H5P_DEFAULT) > 0 ?
                           H5Dopen2(h5_file, dataset.c_str(), H5P_DEFAULT) :
                           -1;
      if (data < 0)
        problem = "the HDF5 file " + h5.string() + " has no dataset " + dataset;
      else
        {
          const hid_t          space = H5Dget_space(data);
          const int            rank  = H5Sget_simple_extent_ndims(space);
          std::vector<hsize_t> dims(std::max(rank, 0));
          H5Sget_simple_extent_dims(space, dims.data(), nullptr);
          const std::optional<std::size_t> size =
            product(std::vector<std::size_t>(dims.begin(), dims.end()));
          // Even compressed, a number takes some bytes of the file (zlib's
          // largest ratio is 1032).
          const std::size_t n = size ? *size : 0;
          if (rank < 0 || !size || n > 1100 * h5_size)
            problem = "the dataset " + dataset + " of " + h5.string() +
                      " has a size that the file cannot hold";
          else
            {
              values.resize(n);
              if (n > 0 && H5Dread(data,
                                   H5T_NATIVE_DOUBLE,
                                   H5S_ALL,
                                   H5S_ALL,
                                   H5P_DEFAULT,
                                   values.data()) < 0)
                problem = "the dataset " + dataset + " of " + h5.string() +
                          " cannot be read as numbers";
              dimensions.assign(dims.begin(), dims.end());
            }
          const hid_t type = H5Dget_type(data);
          unsigned_max     = H5Tget_class(type) == H5T_INTEGER &&
                             H5Tget_sign(type) == H5T_SGN_NONE ?
                               largest_unsigned(H5Tget_size(type)) :
                               -1.;
          H5Tclose(type);
          H5Sclose(space);
          H5Dclose(data);
        }
      H5Fclose(h5_file);
      if (!problem.empty())
        fail(what + ": " + problem);
      return values;
    }

    std::vector<double>
    XdmfReader::data_item(const ptree              &node,
                          const std::string        &what,
                          std::vector<std::size_t> &dimensions,
                          double                   *unsigned_max) const
    {
      const auto item = node.get_child_optional("DataItem");
      if (!item)
        fail(what + " has no DataItem");
      const std::string item_type = attribute(*item, "ItemType");
      if (!item_type.empty() && item_type != "Uniform")
        fail(what + ": DataItem ItemType = '" + item_type +
             "' is not supported (Uniform only)");
      if (!attribute(*item, "Reference").empty())
        fail(what + ": DataItem references are not supported");
      std::vector<std::size_t> declared;
      {
        std::istringstream words(attribute(*item, "Dimensions"));
        std::string        word;
        while (words >> word)
          {
            char *end = nullptr;
            errno     = 0;
            declared.push_back(std::strtoull(word.c_str(), &end, 10));
            if (*end != '\0' || word[0] == '-' || errno == ERANGE)
              fail(what + ": the DataItem Dimensions '" +
                   attribute(*item, "Dimensions") + "' are not counts");
          }
      }
      if (declared.empty())
        fail(what + ": the DataItem has no Dimensions");
      const std::optional<std::size_t> size = product(declared);
      if (!size)
        fail(what + ": the DataItem Dimensions '" +
             attribute(*item, "Dimensions") +
             "' make more numbers than a computer can hold");
      const std::size_t n = *size;

      std::string format = attribute(*item, "Format");
      if (format.empty())
        format = "XML";
      std::vector<double> values;
      double              largest = -1; // of an unsigned integer type
      const std::string   content = [&] {
        std::string text = item->data();
        const auto  b    = text.find_first_not_of(" \t\r\n");
        const auto  e    = text.find_last_not_of(" \t\r\n");
        return b == std::string::npos ? std::string() :
                                          text.substr(b, e - b + 1);
      }();
      if (format == "XML")
        {
          std::istringstream words(content);
          std::string        word;
          while (words >> word)
            {
              char        *end   = nullptr;
              const double value = std::strtod(word.c_str(), &end);
              if (*end != '\0')
                fail(what + ": '" + word +
                     "' in the XML DataItem is not a "
                     "number");
              values.push_back(value);
            }
          if (attribute(*item, "NumberType") == "UInt" ||
              attribute(*item, "NumberType") == "UChar")
            {
              const std::string precision = attribute(*item, "Precision");
              largest                     = largest_unsigned(
                precision.empty() ?
                  (attribute(*item, "NumberType") == "UChar" ? 1 : 4) :
                  std::strtoul(precision.c_str(), nullptr, 10));
            }
        }
      else if (format == "HDF")
        {
          std::vector<std::size_t> stored;
          values = read_hdf5(content, what, stored, largest);
          // (N, 3) is not (3, N): the shapes must agree, not only the sizes.
          if (without_ones(stored) != without_ones(declared))
            fail(what + ": the DataItem's Dimensions '" +
                 attribute(*item, "Dimensions") +
                 "' are not those of its "
                 "HDF5 dataset " +
                 content + " (" + to_string(stored) + ")");
        }
      else
        fail(what + ": DataItem Format = '" + format +
             "' is not supported (HDF or XML)");
      if (values.size() != n)
        fail(what + ": the DataItem holds " + std::to_string(values.size()) +
             " numbers, but its Dimensions '" + attribute(*item, "Dimensions") +
             "' need " + std::to_string(n) + " (truncated data?)");
      dimensions = declared;
      if (unsigned_max != nullptr)
        *unsigned_max = largest;
      return values;
    }

    void
    XdmfReader::read_topology(const ptree       &topology,
                              const std::string &what,
                              const unsigned int vtk_type,
                              const unsigned int nodes,
                              FieldFile         &result) const
    {
      std::vector<std::size_t> dims;
      const auto               connectivity = data_item(topology, what, dims);
      if (dims.back() != nodes || connectivity.size() % nodes != 0)
        fail(what + "'s DataItem does not have " + std::to_string(nodes) +
             " nodes per cell");
      for (std::size_t c = 0; c < connectivity.size() / nodes; ++c)
        {
          std::vector<unsigned int> cell(nodes);
          for (unsigned int v = 0; v < nodes; ++v)
            {
              const double p = connectivity[nodes * c + v];
              if (p != std::floor(p))
                fail("cell " + std::to_string(c) + " of " + what +
                     " has a point index that is not an integer");
              if (!(p >= 0 && p < result.points.size()))
                fail("cell " + std::to_string(c) + " of " + what +
                     " refers to a point that does not exist");
              cell[v] = static_cast<unsigned int>(p);
            }
          result.cells.push_back(cell);
          result.cell_types.push_back(vtk_type);
        }
    }

    FieldFile
    XdmfReader::read()
    {
      ptree tree;
      try
        {
          std::ifstream in(file, std::ios::binary);
          if (!in.good())
            fail("it cannot be opened");
          std::ostringstream text;
          text << in.rdbuf();
          if (nested_too_deep(text.str()))
            fail("its XML elements nest more than " +
                 std::to_string(max_nesting_depth) + " deep");
          std::istringstream xml(text.str());
          boost::property_tree::read_xml(xml, tree);
        }
      catch (const boost::property_tree::xml_parser_error &exc)
        {
          fail("it is not valid XML (" + exc.message() + " at line " +
               std::to_string(exc.line()) + ")");
        }
      const auto domain = tree.get_child_optional("Xdmf.Domain");
      if (!domain)
        fail("it is not an XDMF file (it has no Xdmf/Domain element)");

      // The grids, collections flattened, in the order of the file.
      std::vector<const ptree *>               grids;
      const std::function<void(const ptree &)> collect = [&](const ptree &n) {
        for (const auto &[name, child] : n)
          if (name == "Grid")
            {
              if (attribute(child, "GridType") == "Collection")
                collect(child);
              else
                grids.push_back(&child);
            }
      };
      collect(*domain);

      const auto topology_type = [](const ptree &topology) {
        std::string type = attribute(topology, "TopologyType");
        return type.empty() ? attribute(topology, "Type") : type;
      };
      const ptree *mesh = nullptr;
      for (const ptree *grid : grids)
        if (const auto topology = grid->get_child_optional("Topology"))
          if (volume_topologies.count(topology_type(*topology)) > 0 &&
              grid->get_child_optional("Geometry"))
            {
              mesh = grid;
              break;
            }
      if (mesh == nullptr)
        fail("it has no Grid with a Topology of tetrahedra or hexahedra and "
             "a Geometry");

      FieldFile                result;
      std::vector<std::size_t> dims;
      {
        const ptree &geometry = mesh->get_child("Geometry");
        std::string  type     = attribute(geometry, "GeometryType");
        if (type.empty())
          type = attribute(geometry, "Type");
        if (!type.empty() && type != "XYZ")
          fail("the GeometryType '" + type + "' is not supported (XYZ)");
        const auto xyz = data_item(geometry, "the Geometry", dims);
        if (dims.size() != 2 || dims[1] != 3)
          fail("the Geometry's DataItem is not of Dimensions 'N 3'");
        result.points.resize(dims[0]);
        for (std::size_t i = 0; i < dims[0]; ++i)
          for (unsigned int d = 0; d < 3; ++d)
            result.points[i][d] = xyz[3 * i + d];
      }
      {
        const ptree &topology = mesh->get_child("Topology");
        const auto [vtk_type, nodes] =
          volume_topologies.at(topology_type(topology));
        read_topology(topology, "the Topology", vtk_type, nodes, result);
      }

      // The attributes, and the faces of the facet grids after the volume
      // cells. Cell data of the mesh cover the volume cells, those of a
      // facet grid its faces: `first` and `count` of each array's cells.
      const std::size_t n_volume_cells = result.cells.size();
      struct CellArray
      {
        FieldArray  array;
        std::size_t first, count;
      };
      std::vector<CellArray> cell_arrays;
      const auto             has_cell_array = [&](const std::string &name) {
        return std::any_of(cell_arrays.begin(),
                           cell_arrays.end(),
                           [&](const CellArray &a) {
                             return a.array.name == name;
                           });
      };
      for (const ptree *grid : grids)
        {
          const auto  topology = grid->get_child_optional("Topology");
          std::size_t first = 0, count = n_volume_cells;
          const bool  facets =
            grid != mesh && topology &&
            volume_topologies.count(topology_type(*topology)) == 0;
          const std::string grid_name =
            "the facet grid '" + attribute(*grid, "Name") + "'";
          if (facets)
            {
              const auto face = face_topologies.find(topology_type(*topology));
              if (face == face_topologies.end())
                continue; // edges or points
              // Facet tags refer to the mesh's points: a Geometry
              // Reference or an xi:include of the mesh's Geometry.
              const auto geometry = grid->get_child_optional("Geometry");
              if (geometry && geometry->get_child_optional("DataItem"))
                fail(grid_name +
                     " has a Geometry of its own; facet tags must refer to "
                     "the points of the mesh");
              first = result.cells.size();
              read_topology(*topology,
                            "the Topology of " + grid_name,
                            face->second.first,
                            face->second.second,
                            result);
              count = result.cells.size() - first;
              result.facet_grids.push_back({attribute(*grid, "Name"), first});
            }
          for (const auto &[name, child] : *grid)
            if (name == "Attribute")
              {
                FieldArray array;
                array.name               = attribute(child, "Name");
                std::string       center = attribute(child, "Center");
                const std::string what =
                  "the Attribute '" + array.name + "'" +
                  (facets ? " of " + grid_name : std::string());
                if (center.empty())
                  center = "Node";
                if ((center != "Node" && center != "Cell") ||
                    (facets && center != "Cell"))
                  continue;
                if (center == "Node" ?
                      result.point_array(array.name) != nullptr :
                      has_cell_array(array.name))
                  continue; // later times of a time series
                double largest = -1;
                array.values   = data_item(child, what, dims, &largest);
                const std::size_t n =
                  center == "Node" ? result.points.size() : count;
                if (dims[0] != n)
                  fail(what + " (Center = " + center + ") has " +
                       std::to_string(dims[0]) + " tuples, but " +
                       (facets ? grid_name : std::string("the mesh")) +
                       " has " + std::to_string(n) +
                       (center == "Node" ? " points" : " cells"));
                array.n_components =
                  array.values.size() / std::max<std::size_t>(n, 1);
                if (n == 0)
                  array.n_components = 1;
                // FEniCS marks the facets without a tag (the interior
                // ones) with the largest value of the unsigned type: no
                // tag, -1.
                if (facets && largest > 0)
                  std::replace(array.values.begin(),
                               array.values.end(),
                               largest,
                               -1.);
                if (center == "Node")
                  result.point_data.push_back(std::move(array));
                else
                  cell_arrays.push_back({std::move(array), first, count});
              }
        }
      // Cell data over all cells: -1 where an array has no values (the
      // faces for the mesh's arrays, the volume cells and the other facet
      // grids for a facet grid's), as the export of the mesh writes them.
      for (CellArray &a : cell_arrays)
        {
          const unsigned int  k = a.array.n_components;
          std::vector<double> values(k * result.cells.size(), -1.);
          std::copy(a.array.values.begin(),
                    a.array.values.end(),
                    values.begin() + k * a.first);
          a.array.values = std::move(values);
          result.cell_data.push_back(std::move(a.array));
        }
      return result;
    }
  } // namespace

  FieldFile
  read_xdmf(const std::string &file)
  {
    return XdmfReader(file).read();
  }
} // namespace sarcomere
