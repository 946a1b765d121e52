// The cell averages in the VTU files are VTK cell data: each piece has a
// <CellData> with one tuple per written cell for each field (fibre and
// sheet with 3 components, J, fibre_strain, fibre_stress, active_stress,
// the law's states), and none of them is point data; on hexahedra (Q2,
// one Lagrange cell per mesh cell), on tetrahedra, and under MPI (each
// rank's piece, and the PVTU record declares the same arrays as
// <PCellData>). The values are the physics: the fibres along x, the
// prescribed active tension Ta = 10 t. With Output/Deformed configuration
// the written points are the reference points plus the displacement.
#include <cmath>
#include <filesystem>

#include "tests.h"
#include "vtu_reader.h"

namespace
{
  const std::string scene = "subsection Mesh\n"
                            " set Upper corner = 2, 1, 1\n"
                            " set Subdivisions = 2, 1, 1\nend\n"
                            "subsection Finite element\n"
                            " set Polynomial degree = 2\nend\n"
                            "subsection Fibres\n set Direction = 1; 0; 0\nend\n"
                            "subsection Active law\n"
                            " set Type = prescribed tension\n"
                            " subsection prescribed tension\n"
                            "  set Tension = 10 * t\n end\nend\n"
                            "subsection Boundary conditions\n"
                            " set Dirichlet = 0: xyz\nend\n"
                            "subsection Time\n set End time = 0.02\n"
                            " set Time step = 0.01\nend\n"
                            "subsection Output\n set Print timing = false\n"
                            "end\n";

  int
  run(const std::string &launcher, const std::string &arguments)
  {
    return std::system((launcher + SARCOMERE_EXECUTABLE + " scene.prm " +
                        arguments + " > /dev/null 2>&1")
                         .c_str());
  }

  unsigned int
  count(const std::string &text, const std::string &what)
  {
    unsigned int n = 0;
    for (auto at = text.find(what); at != std::string::npos;
         at      = text.find(what, at + 1))
      ++n;
    return n;
  }

  // The cell data of one VTU piece at time t: sizes and values.
  void
  check_piece(const std::string &file_name, const double t)
  {
    const std::string  file       = read_file(file_name);
    const auto         at         = file.find("<Piece");
    const std::string  tag        = file.substr(at, file.find('>', at) - at);
    const unsigned int n_cells    = std::stoul(attribute(tag, "NumberOfCells"));
    const auto         cell_data  = file.find("<CellData>");
    const auto         point_data = file.find("<PointData");
    deallog << file_name << ": " << n_cells << " cells, CellData "
            << (cell_data != std::string::npos ? "present" : "MISSING")
            << std::endl;
    bool sizes = true, only_cell_data = true;
    for (const auto &[name, n_components] :
         std::vector<std::pair<std::string, unsigned int>>{{"fibre", 3},
                                                           {"sheet", 3},
                                                           {"J", 1},
                                                           {"fibre_strain", 1},
                                                           {"fibre_stress", 1},
                                                           {"active_stress",
                                                            1}})
      {
        const std::string named = "Name=\"" + name + "\"";
        only_cell_data          = only_cell_data && count(file, named) == 1 &&
                         file.find(named) > cell_data;
        const auto values  = read_data_array(file, name);
        const bool size_ok = values.size() == n_components * n_cells;
        sizes              = sizes && size_ok;
        if (name == "fibre" && size_ok)
          {
            double deviation = 0;
            for (unsigned int c = 0; c < n_cells; ++c)
              deviation = std::max({deviation,
                                    std::abs(values[3 * c] - 1),
                                    std::abs(values[3 * c + 1]),
                                    std::abs(values[3 * c + 2])});
            deallog << "  fibre = (1, 0, 0) in every cell: "
                    << (deviation < 1e-12 ? "yes" : "NO") << std::endl;
          }
        if (name == "active_stress" && size_ok)
          {
            double deviation = 0;
            for (const double s : values)
              deviation = std::max(deviation, std::abs(s - 10 * t));
            deallog << "  active_stress = Ta(" << t << ") = " << 10 * t
                    << " in every cell: " << (deviation < 1e-12 ? "yes" : "NO")
                    << std::endl;
          }
      }
    deallog << "  6 arrays with one tuple per cell: " << (sizes ? "yes" : "NO")
            << ", cell data only (not point data): "
            << (only_cell_data ? "yes" : "NO") << ", displacement point data: "
            << (file.find("Name=\"displacement\"") > point_data ? "yes" : "NO")
            << std::endl;
  }
} // namespace

int
main()
{
  LogInitializer log(6, /*with_mpi=*/false);
  setenv("OMPI_ALLOW_RUN_AS_ROOT", "1", 0);
  setenv("OMPI_ALLOW_RUN_AS_ROOT_CONFIRM", "1", 0);
  write_file("scene.prm", scene);

  deallog << "hexahedra: exit status " << run("", "--set Output/Directory=hex")
          << std::endl;
  check_piece("hex/solution-00002.vtu", 0.02);
  check_piece("hex/solution-00000.vtu", 0);

  deallog << "tetrahedra: exit status "
          << run("",
                 "--set Output/Directory=tet --set \"Mesh/Type=box "
                 "tetrahedra\"")
          << std::endl;
  check_piece("tet/solution-00002.vtu", 0.02);

  deallog << "2 MPI ranks: exit status "
          << run("mpirun -np 2 --oversubscribe ",
                 "--set Output/Directory=np2 --set \"Mesh/Subdivisions=4, 1, "
                 "1\"")
          << std::endl;
  check_piece("np2/solution-00002.0000.vtu", 0.02);
  check_piece("np2/solution-00002.0001.vtu", 0.02);
  const std::string pvtu = read_file("np2/solution-00002.pvtu");
  deallog << "PVTU: PCellData declares fibre (3 components) and "
             "active_stress: "
          << (pvtu.find("<PCellData>") != std::string::npos &&
                  pvtu.find("Name=\"fibre\" NumberOfComponents=\"3\"") >
                    pvtu.find("<PCellData>") &&
                  pvtu.find("Name=\"active_stress\"") >
                    pvtu.find("<PCellData>") ?
                "yes" :
                "NO")
          << std::endl;

  // The deformed configuration: points = reference points + displacement.
  deallog << "deformed: exit status "
          << run("",
                 "--set Output/Directory=deformed --set \"Output/Deformed "
                 "configuration=true\"")
          << std::endl;
  const std::string reference = read_file("hex/solution-00002.vtu");
  const std::string deformed  = read_file("deformed/solution-00002.vtu");
  const auto        X         = read_data_array(reference, "Points");
  const auto        x         = read_data_array(deformed, "Points");
  const auto        u         = read_data_array(reference, "displacement");
  double            largest_u = 0, deviation = X.size() == x.size() ? 0 : 1;
  for (unsigned int i = 0; i < X.size() && X.size() == u.size(); ++i)
    {
      largest_u = std::max(largest_u, std::abs(u[i]));
      deviation = std::max(deviation, std::abs(x[i] - X[i] - u[i]));
    }
  deallog << "largest |u_i| " << largest_u
          << ", written points = reference points + u: "
          << (largest_u > 1e-3 && deviation < 1e-6 ? "yes" : "NO") << std::endl;
}
