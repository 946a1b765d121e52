// The VTU and XDMF readers: every VTU encoding of tests/data/encodings
// (ascii, inline base64, appended raw and base64, with and without zlib,
// UInt32 and UInt64 headers; Float64, Float32, Int32, UInt8, Int64 arrays)
// and the XDMF/HDF5 file give the same points, cells and arrays; and on the
// Land Problem 3 coarse mesh the fibres of the VTU and the XDMF file,
// matched to the vertices by coordinates, are those of the text file. The
// quadrilaterals of the XDMF file's facet grid follow its volume cells, with
// their tags (face i has tag i % 3) and -1 on the volume cells.
#include <sarcomere/io/field_file.h>
#include <sarcomere/io/mesh_field.h>
#include <sarcomere/mesh/mesh.h>
#include <sarcomere/scene.h>

#include <algorithm>
#include <cmath>

#include "tests.h"

using namespace sarcomere;

namespace
{
  const std::string data = std::string(SARCOMERE_SOURCE_DIR) + "/tests/data/";

  // The largest difference between two arrays (infinite if their shapes
  // differ).
  double
  difference(const FieldArray *a, const FieldArray *b)
  {
    if (a == nullptr || b == nullptr || a->n_components != b->n_components ||
        a->values.size() != b->values.size())
      return INFINITY;
    double d = 0;
    for (unsigned int i = 0; i < a->values.size(); ++i)
      d = std::max(d, std::abs(a->values[i] - b->values[i]));
    return d;
  }

  std::string
  verdict(const double d, const double tolerance)
  {
    return d <= tolerance ? "same" : "DIFFERENT";
  }
} // namespace

int
main()
{
  LogInitializer log;

  const FieldFile reference = read_field_file(data + "encodings/ascii.vtu");
  deallog << "ascii.vtu: " << reference.points.size() << " points, "
          << reference.cells.size() << " cells; " << reference.array_names()
          << std::endl;
  for (const std::string name : {"binary",
                                 "binary_zlib",
                                 "appended_raw",
                                 "appended_raw_zlib",
                                 "appended_base64",
                                 "appended_base64_zlib"})
    {
      const FieldFile file =
        read_field_file(data + "encodings/" + name + ".vtu");
      double points = file.points.size() == reference.points.size() ? 0 : 1;
      for (unsigned int i = 0; i < file.points.size() && points == 0; ++i)
        points = std::max(points, file.points[i].distance(reference.points[i]));
      deallog << name << ".vtu: points " << verdict(points, 0) << ", cells "
              << (file.cells == reference.cells &&
                      file.cell_types == reference.cell_types ?
                    "same" :
                    "DIFFERENT");
      for (const std::string array : {"fibres", "depolarization_time", "label"})
        deallog << ", " << array << ' '
                << verdict(difference(file.point_array(array),
                                      reference.point_array(array)),
                           0);
      // Float32 values: 7 digits of the Float64 ones.
      deallog << ", fibres32 "
              << verdict(difference(file.point_array("fibres32"),
                                    reference.point_array("fibres")),
                         1e-7)
              << ", material "
              << verdict(difference(file.cell_array("material"),
                                    reference.cell_array("material")),
                         0)
              << std::endl;
    }

  const FieldFile xdmf = read_field_file(data + "problem3_fibres.xdmf");
  deallog << "problem3_fibres.xdmf: " << xdmf.points.size() << " points, "
          << xdmf.cells.size() << " cells; " << xdmf.array_names() << std::endl;
  double points = xdmf.points.size() == reference.points.size() ? 0 : 1;
  for (unsigned int i = 0; i < xdmf.points.size() && points == 0; ++i)
    points = std::max(points, xdmf.points[i].distance(reference.points[i]));
  const std::size_t n_volume = reference.cells.size();
  deallog << "xdmf: points " << verdict(points, 0) << ", volume cells "
          << (xdmf.cells.size() > n_volume &&
                  std::equal(reference.cells.begin(),
                             reference.cells.end(),
                             xdmf.cells.begin()) ?
                "same" :
                "DIFFERENT");
  bool tags_as_written = xdmf.cell_array("facet_tags") != nullptr;
  for (std::size_t c = 0; c < xdmf.cells.size() && tags_as_written; ++c)
    tags_as_written = xdmf.cell_array("facet_tags")->values[c] ==
                        (c < n_volume ? -1. : double((c - n_volume) % 3)) &&
                      xdmf.cell_types[c] == (c < n_volume ? 12u : 9u);
  deallog << ", facet grid '" << xdmf.facet_grids.at(0).name << "' of "
          << xdmf.cells.size() - n_volume << " quadrilaterals, tags as "
          << "written: " << (tags_as_written ? "yes" : "NO");
  for (const std::string array : {"fibres", "depolarization_time", "label"})
    deallog << ", " << array << ' '
            << verdict(difference(xdmf.point_array(array),
                                  reference.point_array(array)),
                       0);
  deallog << std::endl;

  // On the mesh: per-vertex fibres of the three formats.
  Scene scene;
  scene.read(std::string(SARCOMERE_SOURCE_DIR) +
               "/tests/land2015_problem3_coarse.prm",
             {});
  Triangulation<3> triangulation;
  make_mesh(scene.mesh, triangulation);
  const std::vector<double> text =
    read_numbers(data + "problem3_fibres.txt", "text");
  for (const std::string file : {"problem3_fibres.vtu",
                                 "problem3_fibres.xdmf",
                                 "encodings/appended_base64_zlib.vtu"})
    {
      const MeshField field = read_mesh_field(
        data + file, "file", "fibres", "array", 3, triangulation, true);
      double d = field.values.size() == text.size() ? 0 : INFINITY;
      for (unsigned int i = 0; i < text.size() && d == 0; ++i)
        d = std::max(d, std::abs(field.values[i] - text[i]));
      deallog << file << " on the mesh: "
              << (field.per_cell ? "per cell" : "per vertex") << ", "
              << field.values.size() / 3 << " vertices, fibres "
              << verdict(d, 0) << " as the text file's" << std::endl;
    }
  const MeshField material =
    read_mesh_field(data + "encodings/appended_raw.vtu",
                    "file",
                    "material",
                    "array",
                    1,
                    triangulation,
                    true);
  // The file's cells are the mesh's, so cell c holds c % 4.
  bool in_order = material.values.size() == triangulation.n_active_cells();
  for (unsigned int c = 0; c < material.values.size(); ++c)
    in_order = in_order && material.values[c] == c % 4;
  deallog << "cell data on the mesh: "
          << (material.per_cell ? "per cell" : "per vertex") << ", "
          << (in_order ? "matched to the cells" : "NOT MATCHED") << std::endl;
}
