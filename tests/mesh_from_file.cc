// Mesh/Type = file: the --write-mesh export of Land Problem 3 (coarse) read
// back as a .vtu mesh exports to the same file (vertices, cells, boundary
// and material ids, fields), and Problem 3 on it runs with the boundary ids
// of the file's faces (the pressure and the Dirichlet ids must exist); the
// XDMF file of tests/data reads as a mesh of the same size. The apex on the
// flat-faced cells of the file differs from that on the ellipsoid's curved
// cells (printed with 4 digits).
#include <cmath>
#include <filesystem>
#include <sstream>
#include <vector>

#include "tests.h"

namespace
{
  const std::string source = SARCOMERE_SOURCE_DIR;
  const std::string scene =
    source + "/tests/land2015_problem3_coarse.prm --set Output/Directory=";

  // The Piece line of a VTU file: its numbers of points and cells.
  std::string
  piece(const std::string &file)
  {
    const std::string text = read_file(file);
    const auto        at   = text.find("<Piece");
    return at == std::string::npos ?
             "no Piece" :
             Utilities::trim(text.substr(at, text.find('>', at) - at + 1));
  }

  std::string
  last_row(const std::string &csv)
  {
    std::istringstream in(csv);
    std::string        line, last;
    while (std::getline(in, line))
      if (!Utilities::trim(line).empty())
        last = line;
    return last;
  }
} // namespace

int
main()
{
  LogInitializer    log(6, /*with_mpi=*/false);
  const std::string cwd = std::filesystem::current_path().string();

  // --write-mesh refuses to replace a file: those of an earlier run of this
  // test go first.
  std::filesystem::remove("first.vtu");
  std::filesystem::remove("second.vtu");
  std::filesystem::remove("xdmf.vtu");
  std::string output;
  int status = run_sarcomere(scene + "run --write-mesh first.vtu", output);
  deallog << "export: exit status " << status << ", " << piece("first.vtu")
          << std::endl;
  const std::string from_file =
    " --set Mesh/Type=file --set \"Mesh/File name=" + cwd + "/first.vtu\"";
  status = run_sarcomere(scene + "run" + from_file + " --write-mesh second.vtu",
                         output);
  deallog << "export of the mesh read back: exit status " << status << ", "
          << (read_file("second.vtu") == read_file("first.vtu") ?
                "identical to the first export" :
                "DIFFERENT from the first export")
          << std::endl;

  // Problem 3 on the generated ellipsoid and on the mesh read back: the
  // same vertices and cells, flat faces instead of the ellipsoid's
  // manifolds, so the apex differs by the geometry only.
  status               = run_sarcomere(scene + "ellipsoid", output);
  const auto ellipsoid = Utilities::split_string_list(
    last_row(read_file("ellipsoid/statistics.csv")), ',');
  status += run_sarcomere(scene + "read_back" + from_file, output);
  const auto read_back = Utilities::split_string_list(
    last_row(read_file("read_back/statistics.csv")), ',');
  const std::string header =
    Utilities::split_string_list(read_file("ellipsoid/statistics.csv"),
                                 '\n')[0];
  const auto names = Utilities::split_string_list(header, ',');
  deallog << "Problem 3 runs: exit status " << status << std::endl;
  for (unsigned int i = 0; i < names.size(); ++i)
    if (names[i] == "apex_endo:z" || names[i] == "apex_epi:z")
      {
        const double a = std::stod(ellipsoid.at(i)),
                     b = std::stod(read_back.at(i));
        deallog << names[i] << ": ellipsoid " << std::setprecision(4) << a
                << ", mesh read back " << b << std::setprecision(6)
                << std::endl;
      }

  status = run_sarcomere(scene +
                           "run --set Mesh/Type=file --set \"Mesh/File "
                           "name=" +
                           source +
                           "/tests/data/problem3_fibres.xdmf\" --write-mesh "
                           "xdmf.vtu",
                         output);
  deallog << "XDMF mesh: exit status " << status << ", " << piece("xdmf.vtu")
          << std::endl;
}
