// Bad input: each case runs the sarcomere executable and must end with a
// non-zero exit and one clear message naming the file, line or entry; a
// failing run must leave the results of an earlier run intact.
#include <filesystem>

#include "tests.h"

namespace
{
  const std::string good_scene =
    "subsection Mesh\n  set Subdivisions = 2, 1, 1\nend\n"
    "subsection Finite element\n  set Polynomial degree = 1\nend\n"
    "subsection Boundary conditions\n  set Dirichlet = 0: xyz\n"
    "  set Pressure boundary ids = 4\n  set Pressure = 0.01*t\nend\n"
    "subsection Time\n  set Time step = 0.5\nend\n"
    "subsection Output\n  set Directory = results\n  set Print timing = false\nend\n";

  void
  run_case(const std::string &name, const std::string &scene, const std::string &extra = "")
  {
    write_file("case.prm", scene);
    std::string  output;
    const int    status = run_sarcomere("case.prm " + extra, output);
    const std::string cwd = std::filesystem::current_path().string();
    output = replace_all(output, cwd + "/", "");
    deallog << name << ": exit status " << status << std::endl << output;
  }
} // namespace

int
main()
{
  LogInitializer log;

  // A good run first: its statistics.csv must survive the bad runs below.
  std::string output;
  write_file("case_good.prm", good_scene);
  deallog << "good run: exit status "
          << run_sarcomere("case_good.prm", output) << std::endl;
  const auto size_before = std::filesystem::file_size("results/statistics.csv");

  run_case("malformed line", good_scene + "subsection Mesh\n  sett Type = box\nend\n");
  run_case("unknown entry", good_scene + "subsection Mesh\n  set Colour = red\nend\n");
  run_case("unknown subsection", good_scene + "subsection Meshes\n  set Type = box\nend\n");
  run_case("value out of range", good_scene + "subsection Finite element\n  set Polynomial degree = 5\nend\n");
  run_case("not a number", good_scene + "subsection Time\n  set Time step = fast\nend\n");
  run_case("missing mesh file", good_scene + "subsection Mesh\n  set Type = gmsh\n  set File name = no_such_mesh.msh\nend\n");
  write_file("corrupt.msh", "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n$Nodes\n1 2 garbage\n");
  run_case("corrupt mesh file", good_scene + "subsection Mesh\n  set Type = gmsh\n  set File name = corrupt.msh\nend\n");
  run_case("boundary id not on the mesh", good_scene + "subsection Boundary conditions\n  set Dirichlet = 7: xyz\nend\n");
  run_case("malformed Dirichlet entry", good_scene + "subsection Boundary conditions\n  set Dirichlet = 0: xw\nend\n");
  run_case("bad expression", good_scene + "subsection Boundary conditions\n  set Pressure = 0.01*tt\nend\n");
  run_case("wrong number of components", good_scene + "subsection Fibres\n  set Direction = 1; 0\nend\n");
  run_case("zero fibre", good_scene + "subsection Fibres\n  set Direction = 0; 0; 0\nend\n");
  run_case("point outside the mesh", good_scene + "subsection Postprocessing\n  set Points = far: 5, 5, 5\nend\n");
  run_case("Guccione without volumetric term", good_scene + "subsection Materials\n  set Passive law = Guccione\nend\n");
  const std::string bcs = good_scene + "subsection Active law\n  set Type = BCS\nend\n";
  run_case("negative mu", bcs, "--set \"Active law/BCS/mu=-70\"");
  run_case("negative Es", bcs, "--set \"Active law/BCS/Es=-3e6\"");
  run_case("negative katp", bcs, "--set \"Active law/BCS/katp=-35\"");
  run_case("n0 above one", bcs, "--set \"Active law/BCS/n0=1.5\"");
  run_case("APD longer than the heart period", bcs,
           "--set \"Activation/Action potential duration=0.9\"");
  write_file("depol_short.txt", "0.1\n0.2\n0.3\n");
  run_case("depolarization file of the wrong length", bcs,
           "--set \"Activation/Depolarization time file=depol_short.txt\"");
  write_file("depol_bad.txt", "0.1 0.2 0.3\n0.4 abc 0.5\n");
  run_case("depolarization file with a bad number", bcs,
           "--set \"Activation/Depolarization time file=depol_bad.txt\"");
  run_case("missing depolarization file", bcs,
           "--set \"Activation/Depolarization time file=no_such_file.txt\"");
  write_file("fibres_short.txt", "1 0 0\n");
  run_case("fibre file of the wrong length", good_scene,
           "--set Fibres/Source=file --set \"Fibres/File name=fibres_short.txt\"");
  run_case("unknown override", good_scene, "--set Mesh/Colour=red");
  run_case("override out of range", good_scene, "--set \"Time/Time step=-1\"");
  deallog << "missing scene file: exit status " << run_sarcomere("no_such_scene.prm", output) << std::endl
          << output;
  deallog << "unknown option: exit status " << run_sarcomere("--frobnicate", output) << std::endl;

  deallog << "earlier statistics.csv intact: "
          << (std::filesystem::file_size("results/statistics.csv") == size_before ? "yes" : "NO")
          << std::endl;
}
