// VTK's XML UnstructuredGrid (.vtu), as VTK, meshio and deal.II write it:
// DataArrays in ascii, inline base64 ("binary") or appended (raw or base64)
// data, optionally compressed with vtkZLibDataCompressor, with UInt32 or
// UInt64 headers, in either byte order.
#include <deal.II/base/exceptions.h>

#include <sarcomere/io/field_file.h>
#include <sarcomere/utilities/input.h>
#include <sarcomere/utilities/input_files.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <functional>
#include <limits>
#include <map>
#include <set>
#include <sstream>
#include <string_view>
#include <tuple>

#include <boost/property_tree/ptree.hpp>
#include <boost/property_tree/xml_parser.hpp>
#include <zlib.h>

namespace sarcomere
{
  namespace
  {
    using boost::property_tree::ptree;

    // The numeric types of a DataArray.
    enum class NumberType
    {
      int8,
      uint8,
      int16,
      uint16,
      int32,
      uint32,
      int64,
      uint64,
      float32,
      float64
    };

    const std::map<std::string, std::pair<NumberType, unsigned int>>
      number_types = {{"Int8", {NumberType::int8, 1}},
                      {"UInt8", {NumberType::uint8, 1}},
                      {"Int16", {NumberType::int16, 2}},
                      {"UInt16", {NumberType::uint16, 2}},
                      {"Int32", {NumberType::int32, 4}},
                      {"UInt32", {NumberType::uint32, 4}},
                      {"Int64", {NumberType::int64, 8}},
                      {"UInt64", {NumberType::uint64, 8}},
                      {"Float32", {NumberType::float32, 4}},
                      {"Float64", {NumberType::float64, 8}}};

    // What one byte of the file can become: zlib's largest ratio is 1032.
    constexpr std::uint64_t max_expansion = 1100;

    class VtuReader
    {
    public:
      explicit VtuReader(const std::string &file)
        : file(file)
      {}

      FieldFile
      read();

    private:
      [[noreturn]] void
      fail(const std::string &what) const
      {
        fail_reading("VTU", file, what);
      }

      std::string
      attribute(const ptree       &node,
                const std::string &name,
                const std::string &fallback) const
      {
        return node.get<std::string>("<xmlattr>." + name, fallback);
      }

      std::size_t
      count(const ptree &node, const std::string &name) const;

      std::string
      base64_decode(std::string_view text, const std::string &what) const;

      std::uint64_t
      header_value(std::string_view bytes, const std::size_t i) const;

      std::string
      payload(std::string_view bytes, const std::string &what) const;

      std::vector<double>
      numbers(const std::string &bytes,
              const std::string &type,
              const std::string &what) const;

      FieldArray
      data_array(const ptree       &node,
                 const std::size_t  n_tuples,
                 const std::string &what) const;

      const std::string     file;
      std::string           text;     // the whole file
      std::string_view      appended; // the bytes after AppendedData's '_'
      std::string           appended_encoding;
      std::set<std::size_t> appended_offsets;
      bool                  big_endian  = false;
      bool                  compressed  = false;
      unsigned int          header_size = 4;
    };

    std::size_t
    VtuReader::count(const ptree &node, const std::string &name) const
    {
      const std::string value = attribute(node, name, "");
      char             *end   = nullptr;
      errno                   = 0;
      const auto n            = std::strtoull(value.c_str(), &end, 10);
      if (value.empty() || *end != '\0' || value[0] == '-' || errno == ERANGE)
        fail("the Piece's " + name + " '" + value + "' is not a count");
      // Even compressed, a point or a cell takes some bytes of the file.
      if (n > max_expansion * text.size())
        fail("the Piece's " + name + " " + value + " is more than a file of " +
             std::to_string(text.size()) + " bytes can hold");
      return n;
    }

    std::string
    VtuReader::base64_decode(std::string_view   text,
                             const std::string &what) const
    {
      // Blocks encoded one after the other (VTK encodes the header and the
      // data separately) end with '=' padding: decoding continues after it.
      static const std::string alphabet =
        "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
      std::string   out;
      std::uint32_t quad    = 0;
      unsigned int  n       = 0;
      unsigned int  padding = 0;
      for (const char c : text)
        {
          if (std::isspace(static_cast<unsigned char>(c)))
            continue;
          unsigned int value = 0;
          if (c == '=')
            ++padding;
          else
            {
              const auto p = alphabet.find(c);
              if (p == std::string::npos || padding > 0)
                fail(what + " is not valid base64 data (character '" +
                     std::string(1, c) + "')");
              value = p;
            }
          quad = (quad << 6) | value;
          if (++n == 4)
            {
              if (padding > 2)
                fail(what + " is not valid base64 data (too much padding)");
              out += static_cast<char>((quad >> 16) & 0xff);
              if (padding < 2)
                out += static_cast<char>((quad >> 8) & 0xff);
              if (padding < 1)
                out += static_cast<char>(quad & 0xff);
              quad = n = padding = 0;
            }
        }
      if (n != 0)
        fail(what + " is truncated (its base64 data end mid-block)");
      return out;
    }

    std::uint64_t
    VtuReader::header_value(std::string_view bytes, const std::size_t i) const
    {
      char buffer[8];
      std::memcpy(buffer, bytes.data() + i * header_size, header_size);
      if (big_endian)
        std::reverse(buffer, buffer + header_size);
      if (header_size == 4)
        {
          std::uint32_t value;
          std::memcpy(&value, buffer, 4);
          return value;
        }
      std::uint64_t value;
      std::memcpy(&value, buffer, 8);
      return value;
    }

    // The data of one binary DataArray from its header onwards: uncompressed
    // [n_bytes][data], or compressed [n_blocks][block size][last block
    // size][compressed size of each block][zlib blocks].
    std::string
    VtuReader::payload(std::string_view bytes, const std::string &what) const
    {
      const auto need = [&](const std::uint64_t n) {
        if (bytes.size() < n)
          fail(what + " is truncated: " + std::to_string(n) +
               " bytes needed, " + std::to_string(bytes.size()) + " there");
      };
      need(header_size);
      if (!compressed)
        {
          const std::uint64_t n = header_value(bytes, 0);
          need(header_size + n);
          return std::string(bytes.substr(header_size, n));
        }
      const std::uint64_t n_blocks = header_value(bytes, 0);
      if (n_blocks > bytes.size())
        fail(what + " has a corrupt compression header");
      need(header_size * (3 + n_blocks));
      const std::uint64_t block_size = header_value(bytes, 1);
      const std::uint64_t last_size  = header_value(bytes, 2);
      std::uint64_t       position   = header_size * (3 + n_blocks);
      std::string         out;
      for (std::uint64_t b = 0; b < n_blocks; ++b)
        {
          const std::uint64_t size = header_value(bytes, 3 + b);
          need(position + size);
          const std::uint64_t expected =
            (b + 1 == n_blocks && last_size != 0) ? last_size : block_size;
          if (expected > max_expansion * size + 1024)
            fail(what + " has a corrupt compression header");
          std::string block(expected, '\0');
          uLongf      length = expected;
          const int   status =
            uncompress(reinterpret_cast<Bytef *>(block.data()),
                       &length,
                       reinterpret_cast<const Bytef *>(bytes.data() + position),
                       size);
          if (status != Z_OK || length != expected)
            fail(what + ": zlib cannot decompress block " +
                 std::to_string(b + 1) + " of " + std::to_string(n_blocks) +
                 " (corrupt or truncated data)");
          out += block;
          position += size;
        }
      return out;
    }

    std::vector<double>
    VtuReader::numbers(const std::string &bytes_in,
                       const std::string &type,
                       const std::string &what) const
    {
      const auto known = number_types.find(type);
      if (known == number_types.end())
        fail(what + " has the unsupported type '" + type + "'");
      const auto [number_type, size] = known->second;
      if (bytes_in.size() % size != 0)
        fail(what + " holds " + std::to_string(bytes_in.size()) +
             " bytes, not a whole number of " + type + " values");
      std::string bytes = bytes_in;
      if (big_endian)
        for (std::size_t i = 0; i < bytes.size(); i += size)
          std::reverse(bytes.begin() + i, bytes.begin() + i + size);
      std::vector<double> values(bytes.size() / size);
      const char         *p   = bytes.data();
      const auto          get = [&](auto v, const std::size_t i) {
        std::memcpy(&v, p + i * sizeof(v), sizeof(v));
        return static_cast<double>(v);
      };
      for (std::size_t i = 0; i < values.size(); ++i)
        switch (number_type)
          {
            case NumberType::int8:
              values[i] = get(std::int8_t(), i);
              break;
            case NumberType::uint8:
              values[i] = get(std::uint8_t(), i);
              break;
            case NumberType::int16:
              values[i] = get(std::int16_t(), i);
              break;
            case NumberType::uint16:
              values[i] = get(std::uint16_t(), i);
              break;
            case NumberType::int32:
              values[i] = get(std::int32_t(), i);
              break;
            case NumberType::uint32:
              values[i] = get(std::uint32_t(), i);
              break;
            case NumberType::int64:
              values[i] = get(std::int64_t(), i);
              break;
            case NumberType::uint64:
              values[i] = get(std::uint64_t(), i);
              break;
            case NumberType::float32:
              values[i] = get(float(), i);
              break;
            case NumberType::float64:
              values[i] = get(double(), i);
              break;
          }
      return values;
    }

    // A DataArray of `n_tuples` tuples (any number if n_tuples is npos).
    FieldArray
    VtuReader::data_array(const ptree       &node,
                          const std::size_t  n_tuples,
                          const std::string &what_in) const
    {
      FieldArray array;
      array.name = attribute(node, "Name", "");
      const std::string what =
        what_in +
        (array.name.empty() ? std::string() : " '" + array.name + "'");
      const std::string components = attribute(node, "NumberOfComponents", "1");
      char             *end        = nullptr;
      const long n_components      = std::strtol(components.c_str(), &end, 10);
      if (*end != '\0' || n_components < 1)
        fail(what + " has NumberOfComponents = '" + components + "'");
      array.n_components       = n_components;
      const std::string type   = attribute(node, "type", "");
      const std::string format = attribute(node, "format", "ascii");
      if (format == "ascii")
        {
          std::istringstream words(node.data());
          std::string        word;
          while (words >> word)
            {
              char        *stop  = nullptr;
              const double value = std::strtod(word.c_str(), &stop);
              if (*stop != '\0')
                fail(what + ": '" + word + "' is not a number");
              array.values.push_back(value);
            }
          if (number_types.count(type) == 0)
            fail(what + " has the unsupported type '" + type + "'");
        }
      else if (format == "binary")
        array.values =
          numbers(payload(base64_decode(node.data(), what), what), type, what);
      else if (format == "appended")
        {
          if (appended.data() == nullptr)
            fail(what + " is appended, but the file has no AppendedData");
          const std::string offset_text = attribute(node, "offset", "");
          char             *stop        = nullptr;
          const auto offset = std::strtoull(offset_text.c_str(), &stop, 10);
          if (offset_text.empty() || *stop != '\0' || offset > appended.size())
            fail(what + " has the offset '" + offset_text +
                 "', beyond the appended data");
          std::string bytes;
          if (appended_encoding == "raw")
            bytes = payload(appended.substr(offset), what);
          else if (appended_encoding == "base64")
            {
              const auto        next = appended_offsets.upper_bound(offset);
              const std::size_t stop_at =
                next == appended_offsets.end() ? appended.size() : *next;
              bytes =
                payload(base64_decode(appended.substr(offset, stop_at - offset),
                                      what),
                        what);
            }
          else
            fail("the AppendedData encoding '" + appended_encoding +
                 "' is not supported (raw or base64)");
          array.values = numbers(bytes, type, what);
        }
      else
        fail(what + " has the unsupported format '" + format +
             "' (ascii, binary or appended)");

      if (array.values.size() % array.n_components != 0 ||
          (n_tuples != std::string::npos &&
           array.values.size() != n_tuples * array.n_components))
        fail(what + " holds " + std::to_string(array.values.size()) +
             " numbers, but " +
             (n_tuples != std::string::npos ?
                std::to_string(n_tuples * array.n_components) :
                "a multiple of " + std::to_string(array.n_components)) +
             " are needed (truncated or inconsistent data)");
      return array;
    }

    FieldFile
    VtuReader::read()
    {
      {
        std::ifstream in(file, std::ios::binary);
        if (!in.good())
          fail("it cannot be opened");
        std::ostringstream content;
        content << in.rdbuf();
        text = content.str();
        if (text.empty())
          fail("it is empty");
      }

      // Appended raw data are not XML: parse the XML before them and keep
      // the bytes after the '_' that starts them.
      std::string xml   = text;
      const auto  start = text.find("<AppendedData");
      if (start != std::string::npos)
        {
          const auto tag_end    = text.find('>', start);
          const auto underscore = tag_end == std::string::npos ?
                                    std::string::npos :
                                    text.find('_', tag_end);
          if (underscore == std::string::npos)
            fail("its AppendedData has no '_' before the data (truncated)");
          auto close = text.rfind("</AppendedData>");
          if (close == std::string::npos || close < underscore)
            close = text.size(); // truncated: sizes are checked per array
          appended = std::string_view(text).substr(underscore + 1,
                                                   close - underscore - 1);
          xml      = text.substr(0, tag_end + 1) + "</AppendedData></VTKFile>";
        }
      if (nested_too_deep(xml))
        fail("its XML elements nest more than " +
             std::to_string(max_nesting_depth) + " deep");
      ptree tree;
      try
        {
          std::istringstream in(xml);
          boost::property_tree::read_xml(in, tree);
        }
      catch (const boost::property_tree::xml_parser_error &exc)
        {
          fail("it is not valid XML (" + exc.message() + " at line " +
               std::to_string(exc.line()) + ")");
        }
      const auto root = tree.get_child_optional("VTKFile");
      if (!root)
        fail("it is not a VTK XML file (it has no VTKFile element)");
      const std::string type = attribute(*root, "type", "");
      if (type != "UnstructuredGrid")
        fail("it holds a VTK '" + type + "', not an UnstructuredGrid");
      const std::string byte_order =
        attribute(*root, "byte_order", "LittleEndian");
      if (byte_order != "LittleEndian" && byte_order != "BigEndian")
        fail("the byte_order '" + byte_order + "' is not supported");
      big_endian               = byte_order == "BigEndian";
      const std::string header = attribute(*root, "header_type", "UInt32");
      if (header != "UInt32" && header != "UInt64")
        fail("the header_type '" + header +
             "' is not supported (UInt32 or UInt64)");
      header_size                  = header == "UInt64" ? 8 : 4;
      const std::string compressor = attribute(*root, "compressor", "");
      if (!compressor.empty() && compressor != "vtkZLibDataCompressor")
        fail("the compressor '" + compressor +
             "' is not supported (only vtkZLibDataCompressor)");
      compressed = !compressor.empty();
      if (const auto data = root->get_child_optional("AppendedData"))
        appended_encoding = attribute(*data, "encoding", "raw");

      const auto grid = root->get_child_optional("UnstructuredGrid");
      if (!grid)
        fail("it has no UnstructuredGrid element");
      std::vector<const ptree *> pieces;
      for (const auto &[name, child] : *grid)
        if (name == "Piece")
          pieces.push_back(&child);
      if (pieces.size() != 1)
        fail("it has " + std::to_string(pieces.size()) +
             " Pieces; one is supported");
      const ptree &piece = *pieces[0];

      // The offsets of all appended arrays: one base64 array ends where the
      // next begins.
      const std::function<void(const ptree &)> collect = [&](const ptree &n) {
        for (const auto &[name, child] : n)
          {
            if (name == "DataArray" &&
                attribute(child, "format", "") == "appended")
              appended_offsets.insert(std::strtoull(
                attribute(child, "offset", "0").c_str(), nullptr, 10));
            collect(child);
          }
      };
      collect(piece);

      const std::size_t n_points = count(piece, "NumberOfPoints");
      const std::size_t n_cells  = count(piece, "NumberOfCells");
      FieldFile         result;

      const auto points = piece.get_child_optional("Points.DataArray");
      if (!points)
        fail("it has no Points DataArray");
      const FieldArray xyz = data_array(*points, n_points, "the Points");
      if (xyz.n_components != 3)
        fail("its Points have " + std::to_string(xyz.n_components) +
             " components, not 3");
      result.points.resize(n_points);
      for (std::size_t i = 0; i < n_points; ++i)
        for (unsigned int d = 0; d < 3; ++d)
          result.points[i][d] = xyz.values[3 * i + d];

      const auto cells = piece.get_child_optional("Cells");
      if (!cells)
        fail("it has no Cells element");
      std::map<std::string, FieldArray> cell_arrays;
      for (const auto &[name, child] : *cells)
        if (name == "DataArray")
          {
            const std::string array_name = attribute(child, "Name", "");
            cell_arrays[array_name] =
              data_array(child,
                         array_name == "connectivity" ? std::string::npos :
                                                        n_cells,
                         "the Cells DataArray");
          }
      for (const std::string name : {"connectivity", "offsets", "types"})
        if (cell_arrays.count(name) == 0)
          fail("its Cells have no '" + name + "' DataArray");
      const auto &connectivity = cell_arrays["connectivity"].values;
      const auto &offsets      = cell_arrays["offsets"].values;
      const auto &types        = cell_arrays["types"].values;
      std::size_t begin        = 0;
      for (std::size_t c = 0; c < n_cells; ++c)
        {
          const double end = offsets[c];
          if (!(end >= begin && end <= connectivity.size()))
            fail("the Cells offset " + std::to_string(c) +
                 " is out of order or beyond the connectivity");
          std::vector<unsigned int> cell;
          for (std::size_t i = begin; i < end; ++i)
            {
              const double p = connectivity[i];
              if (!(p >= 0 && p < n_points && p == std::floor(p)))
                fail("cell " + std::to_string(c) +
                     " refers to a point index that does not exist");
              cell.push_back(static_cast<unsigned int>(p));
            }
          const double t = types[c];
          if (!(t >= 0 && t <= 255 && t == std::floor(t)) ||
              vtk_cell_dimension(t) < 0)
            fail("cell " + std::to_string(c) + " has the type " +
                 format_number(t) + ", which is no VTK cell type");
          const unsigned int type = t;
          result.cell_types.push_back(type);
          result.cells.push_back(std::move(cell));
          begin = static_cast<std::size_t>(end);
        }

      for (const auto &[section, n, arrays] :
           {std::make_tuple("PointData", n_points, &result.point_data),
            std::make_tuple("CellData", n_cells, &result.cell_data)})
        if (const auto data = piece.get_child_optional(section))
          for (const auto &[name, child] : *data)
            if (name == "DataArray")
              {
                arrays->push_back(data_array(
                  child, n, "the " + std::string(section) + " DataArray"));
                if (arrays->back().name.empty())
                  fail("a " + std::string(section) + " DataArray has no Name");
              }
      return result;
    }
  } // namespace

  FieldFile
  read_vtu(const std::string &file)
  {
    return VtuReader(file).read();
  }
} // namespace sarcomere
