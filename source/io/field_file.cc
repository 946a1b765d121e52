#include <deal.II/base/exceptions.h>

#include <sarcomere/io/field_file.h>

#include <algorithm>
#include <cctype>
#include <filesystem>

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

    std::string
    extension(const std::string &file)
    {
      std::string e = std::filesystem::path(file).extension().string();
      std::transform(e.begin(), e.end(), e.begin(), [](unsigned char c) {
        return std::tolower(c);
      });
      return e;
    }
  } // namespace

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

  bool
  is_field_file(const std::string &file)
  {
    const std::string e = extension(file);
    return e == ".vtu" || e == ".xdmf" || e == ".xmf";
  }

  FieldFile
  read_field_file(const std::string &file)
  {
    AssertThrow(is_field_file(file),
                ExcMessage(file + " is neither a .vtu nor an .xdmf file."));
    std::error_code code;
    AssertThrow(std::filesystem::is_regular_file(file, code),
                ExcMessage("Cannot open " + file +
                           (std::filesystem::exists(file, code) ?
                              ": it is not a regular file." :
                              ": it does not exist.")));
    FieldFile result =
      extension(file) == ".vtu" ? read_vtu(file) : read_xdmf(file);
    result.file_name = file;
    return result;
  }
} // namespace sarcomere
