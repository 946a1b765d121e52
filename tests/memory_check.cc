// Mesh/Memory check: a mesh whose estimated memory exceeds Mesh/Memory
// limit gets one warning on stderr and the run goes on (warn, the default),
// stops with an error naming the entry (error), or nothing (off). The
// estimate counts the MPI ranks: 2 cells x 20 kB + ranks x 200 MB, so that a
// limit of 1 MB is exceeded on any machine. Generated meshes (checked by
// the scene and by make_mesh()), a .vtu file and a Gmsh file; under mpirun
// one warning for the job, naming its 2 ranks.
#include <array>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <sstream>

#include "tests.h"

namespace
{
  const std::string scene =
    "subsection Mesh\n  set Subdivisions = 2, 1, 1\nend\n"
    "subsection Finite element\n  set Polynomial degree = 1\nend\n"
    "subsection Boundary conditions\n  set Dirichlet = 0: xyz\n"
    "  set Pressure boundary ids = 4\n  set Pressure = 0.01*t\nend\n"
    "subsection Time\n  set Time step = 0.5\nend\n"
    "subsection Output\n  set Directory = results\n  set Print timing = "
    "false\n  set Write VTU = false\nend\n";

  const std::string small_limit = " --set \"Mesh/Memory limit=0.001\"";

  // Runs `launcher` sarcomere case.prm --quiet `arguments` and logs the
  // exit status and the lines of its output that are warnings or errors,
  // with the number of warnings.
  void
  run_case(const std::string &name,
           const std::string &arguments,
           const std::string &launcher = "")
  {
    const std::string command = launcher + SARCOMERE_EXECUTABLE +
                                " case.prm --quiet " + arguments + " 2>&1";
    FILE *pipe = popen(command.c_str(), "r");
    AssertThrow(pipe != nullptr, ExcMessage("cannot run " + command));
    std::string           output;
    std::array<char, 512> buffer;
    while (fgets(buffer.data(), buffer.size(), pipe) != nullptr)
      output += buffer.data();
    const int status = pclose(pipe);
    output =
      replace_all(output, std::filesystem::current_path().string() + "/", "");
    deallog << name << ": exit status "
            << (WIFEXITED(status) ? WEXITSTATUS(status) : -1) << std::endl;
    std::istringstream lines(output);
    std::string        line;
    unsigned int       n_warnings = 0;
    while (std::getline(lines, line))
      if (line.find("warning") != std::string::npos ||
          line.find("error") != std::string::npos)
        {
          n_warnings += line.find("sarcomere: warning") == 0;
          deallog << line << std::endl;
        }
    deallog << "warnings: " << n_warnings << std::endl;
  }

  // A Gmsh 2.2 file of the two hexahedra of the box [0, 2] x [0, 1] x [0, 1],
  // the face x = 0 tagged 1.
  const std::string two_hexahedra =
    "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$Nodes\n12\n"
    "1 0 0 0\n2 1 0 0\n3 2 0 0\n4 0 1 0\n5 1 1 0\n6 2 1 0\n"
    "7 0 0 1\n8 1 0 1\n9 2 0 1\n10 0 1 1\n11 1 1 1\n12 2 1 1\n"
    "$EndNodes\n$Elements\n3\n"
    "1 3 2 1 1 1 4 10 7\n"
    "2 5 2 10 1 1 2 5 4 7 8 11 10\n"
    "3 5 2 10 1 2 3 6 5 8 9 12 11\n"
    "$EndElements\n";
} // namespace

int
main()
{
  LogInitializer log(6, /*with_mpi=*/false);
  // mpirun refuses to start as root unless told to.
  setenv("OMPI_ALLOW_RUN_AS_ROOT", "1", 0);
  setenv("OMPI_ALLOW_RUN_AS_ROOT_CONFIRM", "1", 0);
  write_file("case.prm", scene);

  run_case("below the limit", "--set \"Mesh/Memory limit=1000\"");
  run_case("warn (default)", small_limit);
  run_case("error", small_limit + " --set \"Mesh/Memory check=error\"");
  run_case("off", small_limit + " --set \"Mesh/Memory check=off\"");
  run_case("no such mode", "--set \"Mesh/Memory check=maybe\"");
  run_case("negative limit", "--set \"Mesh/Memory limit=-1\"");

  // The cells of mesh files are counted once the file is read.
  // --write-mesh refuses to replace a file: the box of an earlier run of
  // this test goes first.
  std::remove("box.vtu");
  std::string output;
  deallog << "export: exit status "
          << run_sarcomere("case.prm --write-mesh box.vtu", output)
          << std::endl;
  const std::string vtu =
    " --set \"Mesh/Type=file\" --set \"Mesh/File name=box.vtu\"";
  run_case(".vtu file, warn", vtu + small_limit);
  run_case(".vtu file, error",
           vtu + small_limit + " --set \"Mesh/Memory check=error\"");
  write_file("two_hexahedra.msh", two_hexahedra);
  const std::string gmsh =
    " --set \"Mesh/Type=gmsh\" --set \"Mesh/File name=two_hexahedra.msh\" "
    "--set \"Boundary conditions/Dirichlet=1: xyz\" "
    "--set \"Boundary conditions/Pressure boundary ids=1\"";
  run_case("Gmsh file, warn", gmsh + small_limit);
  run_case("Gmsh file, error",
           gmsh + small_limit + " --set \"Mesh/Memory check=error\"");

  // Two ranks: twice the overhead, one warning.
  run_case("2 MPI ranks, warn",
           small_limit + " --set \"Output/Directory=results_mpi\"",
           "mpirun -np 2 --oversubscribe ");
}
