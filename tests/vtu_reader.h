// Reads the DataArrays of a VTU file as deal.II writes them: format="binary"
// is the base64 of a header of UInt32 (number of blocks, block size, size of
// the last block, compressed size of each block) followed by the base64 of
// the zlib-compressed blocks; format="ascii" (the cell data) is the numbers
// as text.
#ifndef sarcomere_tests_vtu_reader_h
#define sarcomere_tests_vtu_reader_h

#include <deal.II/base/exceptions.h>

#include <algorithm>
#include <cctype>
#include <cstdint>
#include <cstring>
#include <sstream>
#include <string>
#include <vector>

#include <zlib.h>

namespace
{
  using namespace dealii;

  std::vector<unsigned char>
  decode_base64(const std::string &text)
  {
    static const std::string alphabet =
      "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    std::vector<unsigned char> bytes;
    unsigned int               buffer = 0, n_bits = 0;
    for (const char c : text)
      {
        if (c == '=')
          break;
        const auto value = alphabet.find(c);
        if (value == std::string::npos)
          continue; // white space
        buffer = (buffer << 6) | value;
        n_bits += 6;
        if (n_bits >= 8)
          {
            n_bits -= 8;
            bytes.push_back((buffer >> n_bits) & 0xff);
          }
      }
    return bytes;
  }

  // The characters of the base64 encoding of `n_bytes` bytes.
  std::size_t
  base64_length(const std::size_t n_bytes)
  {
    return 4 * ((n_bytes + 2) / 3);
  }

  // The uncompressed bytes of one binary DataArray's text.
  std::vector<unsigned char>
  decode_data_array(std::string text)
  {
    text.erase(std::remove_if(text.begin(),
                              text.end(),
                              [](const char c) {
                                return std::isspace(
                                  static_cast<unsigned char>(c));
                              }),
               text.end());
    // The first UInt32 (in the first 8 characters) is the number of blocks,
    // which fixes the length of the header.
    const std::vector<unsigned char> first = decode_base64(text.substr(0, 8));
    std::uint32_t                    n_blocks;
    std::memcpy(&n_blocks, first.data(), 4);
    const std::size_t                header_bytes = 4 * (3 + n_blocks);
    const std::size_t                header_chars = base64_length(header_bytes);
    const std::vector<unsigned char> header_data =
      decode_base64(text.substr(0, header_chars));
    std::vector<std::uint32_t> header(3 + n_blocks);
    std::memcpy(header.data(), header_data.data(), header_bytes);
    const std::vector<unsigned char> compressed =
      decode_base64(text.substr(header_chars));

    std::vector<unsigned char> result;
    std::size_t                offset = 0;
    for (unsigned int b = 0; b < n_blocks; ++b)
      {
        uLongf size = (b + 1 == n_blocks) ? header[2] : header[1];
        std::vector<unsigned char> block(size);
        AssertThrow(offset + header[3 + b] <= compressed.size(),
                    ExcMessage("truncated DataArray"));
        AssertThrow(uncompress(block.data(),
                               &size,
                               compressed.data() + offset,
                               header[3 + b]) == Z_OK,
                    ExcMessage("zlib could not decompress a DataArray"));
        block.resize(size);
        result.insert(result.end(), block.begin(), block.end());
        offset += header[3 + b];
      }
    return result;
  }

  std::string
  attribute(const std::string &tag, const std::string &name)
  {
    const auto start = tag.find(name + "=\"");
    if (start == std::string::npos)
      return "";
    const auto begin = start + name.size() + 2;
    return tag.substr(begin, tag.find('"', begin) - begin);
  }

  // The values of the DataArray `name` (the first one with that name) as
  // doubles, whatever its number type, binary or ascii.
  std::vector<double>
  read_data_array(const std::string &file, const std::string &name)
  {
    // Points is the one DataArray of <Points>, without a name.
    const std::size_t anchor =
      file.find(name == "Points" ? "<Points>" : "Name=\"" + name + "\"");
    AssertThrow(anchor != std::string::npos,
                ExcMessage("no DataArray " + name));
    const std::size_t start   = name == "Points" ?
                                  file.find("<DataArray", anchor) :
                                  file.rfind("<DataArray", anchor);
    const auto        tag_end = file.find('>', start);
    const std::string tag     = file.substr(start, tag_end - start);
    const auto        end     = file.find("</DataArray>", tag_end);
    if (attribute(tag, "format") == "ascii")
      {
        std::istringstream  in(file.substr(tag_end + 1, end - tag_end - 1));
        std::vector<double> values;
        for (double x; in >> x;)
          values.push_back(x);
        return values;
      }
    AssertThrow(attribute(tag, "format") == "binary",
                ExcMessage("DataArray " + name +
                           " is neither binary nor "
                           "ascii"));
    const std::vector<unsigned char> bytes =
      decode_data_array(file.substr(tag_end + 1, end - tag_end - 1));

    const std::string   type = attribute(tag, "type");
    std::vector<double> values;
    const auto          convert = [&](auto zero) {
      using T = decltype(zero);
      AssertThrow(bytes.size() % sizeof(T) == 0,
                  ExcMessage("bad size of " + name));
      values.resize(bytes.size() / sizeof(T));
      for (std::size_t i = 0; i < values.size(); ++i)
        {
          T value;
          std::memcpy(&value, bytes.data() + i * sizeof(T), sizeof(T));
          values[i] = static_cast<double>(value);
        }
    };
    if (type == "Float64")
      convert(double());
    else if (type == "Float32")
      convert(float());
    else if (type == "Int32")
      convert(std::int32_t());
    else if (type == "Int64")
      convert(std::int64_t());
    else if (type == "UInt8")
      convert(std::uint8_t());
    else
      AssertThrow(false, ExcMessage("DataArray " + name + " has type " + type));
    return values;
  }
} // namespace

#endif
