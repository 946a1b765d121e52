// Bad input: each case runs the sarcomere executable and must end with a
// non-zero exit and one clear message naming the file, line or entry (an
// unknown entry also its subsection and the entry meant); a failing run
// must leave the results of an earlier run intact.
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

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

  // With `errors_only`, of the output only the lines with "error:", and
  // without the last residual and KINSOL's reason (the Newton history of a
  // diverging run depends on round-off).
  void
  run_case(const std::string &name,
           const std::string &scene,
           const std::string &extra       = "",
           const bool         errors_only = false)
  {
    write_file("case.prm", scene);
    std::string       output;
    const int         status = run_sarcomere("case.prm " + extra, output);
    const std::string cwd    = std::filesystem::current_path().string();
    output                   = replace_all(output, cwd + "/", "");
    // The memory of the machine is not part of the expected output.
    output = std::regex_replace(output,
                                std::regex("this machine has [0-9.e+]+ GB"),
                                "this machine has N GB");
    if (errors_only)
      {
        std::istringstream lines(output);
        output.clear();
        for (std::string line; std::getline(lines, line);)
          if (line.find("error:") != std::string::npos)
            output += std::regex_replace(
                        std::regex_replace(line,
                                           std::regex("last residual [^;]*"),
                                           "last residual R"),
                        std::regex("KINSOL: [^.]*\\."),
                        "KINSOL: (its reason).") +
                      "\n";
      }
    deallog << name << ": exit status " << status << std::endl << output;
  }

  // A small ASCII Gmsh 2.2 mesh of [0, 2] x [0, 1] x [0, 1]: two hexahedra
  // and the faces x = 0 (tag 1) and x = 2 (tag 2). With `twisted`, two
  // vertices of the top face of the second hexahedron are swapped, which
  // makes it self-intersecting.
  std::string
  two_hexahedra(const bool twisted)
  {
    std::ostringstream msh;
    msh << "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$Nodes\n12\n";
    const int nodes[12][3] = {{0, 0, 0},
                              {1, 0, 0},
                              {2, 0, 0},
                              {0, 1, 0},
                              {1, 1, 0},
                              {2, 1, 0},
                              {0, 0, 1},
                              {1, 0, 1},
                              {2, 0, 1},
                              {0, 1, 1},
                              {1, 1, 1},
                              {2, 1, 1}};
    for (unsigned int i = 0; i < 12; ++i)
      msh << i + 1 << ' ' << nodes[i][0] << ' ' << nodes[i][1] << ' '
          << nodes[i][2] << '\n';
    msh << "$EndNodes\n$Elements\n4\n"
        << "1 3 2 1 1 1 4 10 7\n"
        << "2 3 2 2 2 3 6 12 9\n"
        << "3 5 2 10 1 1 2 5 4 7 8 11 10\n"
        << "4 5 2 10 1 2 3 6 5 8 9 " << (twisted ? "11 12" : "12 11") << "\n"
        << "$EndElements\n";
    return msh.str();
  }
} // namespace

int
main()
{
  LogInitializer log;

  // A good run first: its statistics.csv must survive the bad runs below.
  std::string output;
  write_file("case_good.prm", good_scene);
  deallog << "good run: exit status " << run_sarcomere("case_good.prm", output)
          << std::endl;
  const auto size_before = std::filesystem::file_size("results/statistics.csv");

  run_case("malformed line",
           good_scene + "subsection Mesh\n  sett Type = box\nend\n");
  run_case("unknown entry",
           good_scene + "subsection Mesh\n  set Colour = red\nend\n");
  // A typo, an entry of another subsection, inside nested subsections:
  // the message names the subsection and what was meant.
  run_case("misspelt entry",
           good_scene + "subsection Mesh\n  set Subdivison = 2, 1, 1\nend\n");
  run_case("entry of another subsection",
           good_scene + "subsection Mesh\n  set Time step = 0.1\nend\n");
  run_case("misspelt entry in a nested subsection",
           good_scene + "subsection Materials\n  subsection neo-Hooke\n"
                        "    # a comment\n    set Shear modulus = 1\n  end\n"
                        "  set Bulk modulu = 10\nend\n");
  run_case("unknown subsection",
           good_scene + "subsection Meshes\n  set Type = box\nend\n");
  run_case("value out of range",
           good_scene +
             "subsection Finite element\n  set Polynomial degree = 5\nend\n");
  run_case("not a number",
           good_scene + "subsection Time\n  set Time step = fast\nend\n");
  run_case(
    "missing mesh file",
    good_scene +
      "subsection Mesh\n  set Type = gmsh\n  set File name = no_such_mesh.msh\nend\n");
  write_file("corrupt.msh",
             "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n$Nodes\n1 2 garbage\n");
  run_case(
    "corrupt mesh file",
    good_scene +
      "subsection Mesh\n  set Type = gmsh\n  set File name = corrupt.msh\nend\n");
  run_case("boundary id not on the mesh",
           good_scene +
             "subsection Boundary conditions\n  set Dirichlet = 7: xyz\nend\n");
  run_case("malformed Dirichlet entry",
           good_scene +
             "subsection Boundary conditions\n  set Dirichlet = 0: xw\nend\n");
  run_case("bad expression",
           good_scene +
             "subsection Boundary conditions\n  set Pressure = 0.01*tt\nend\n");
  run_case("wrong number of components",
           good_scene + "subsection Fibres\n  set Direction = 1; 0\nend\n");
  run_case("zero fibre",
           good_scene + "subsection Fibres\n  set Direction = 0; 0; 0\nend\n");
  run_case("point outside the mesh",
           good_scene +
             "subsection Postprocessing\n  set Points = far: 5, 5, 5\nend\n");
  run_case("Guccione without volumetric term",
           good_scene +
             "subsection Materials\n  set Passive law = Guccione\nend\n");
  run_case("every degree of freedom fixed",
           replace_all(good_scene,
                       "set Dirichlet = 0: xyz",
                       "set Dirichlet = 0: xyz; 1: xyz; 2: xyz; 3: xyz; 4: "
                       "xyz; 5: xyz"));
  run_case("shear modulus beyond double precision",
           good_scene,
           "--set \"Materials/neo-Hooke/Shear modulus=1e308\"");
  // The good scene has linear elements, which the mixed forms cannot use.
  run_case("mixed penalty on linear elements",
           good_scene + "subsection Materials\n  set Passive law = Guccione\n"
                        "  set Incompressibility = mixed penalty\nend\n");
  run_case("mixed penalty without bulk modulus",
           good_scene + "subsection Materials\n  set Passive law = Guccione\n"
                        "  set Incompressibility = mixed penalty\n"
                        "  set Bulk modulus = 0\nend\n",
           "--set \"Finite element/Polynomial degree=2\"");
  const std::string bcs =
    good_scene + "subsection Active law\n  set Type = BCS\nend\n";
  run_case("negative mu", bcs, "--set \"Active law/BCS/mu=-70\"");
  run_case("negative Es", bcs, "--set \"Active law/BCS/Es=-3e6\"");
  run_case("negative katp", bcs, "--set \"Active law/BCS/katp=-35\"");
  run_case("n0 above one", bcs, "--set \"Active law/BCS/n0=1.5\"");
  run_case("APD longer than the heart period",
           bcs,
           "--set \"Activation/Action potential duration=0.9\"");
  write_file("depol_short.txt", "0.1\n0.2\n0.3\n");
  run_case("depolarization file of the wrong length",
           bcs,
           "--set \"Activation/Depolarization time file=depol_short.txt\"");
  write_file("depol_bad.txt", "0.1 0.2 0.3\n0.4 abc 0.5\n");
  run_case("depolarization file with a bad number",
           bcs,
           "--set \"Activation/Depolarization time file=depol_bad.txt\"");
  run_case("missing depolarization file",
           bcs,
           "--set \"Activation/Depolarization time file=no_such_file.txt\"");
  write_file("fibres_short.txt", "1 0 0\n");
  run_case(
    "fibre file of the wrong length",
    good_scene,
    "--set Fibres/Source=file --set \"Fibres/File name=fibres_short.txt\"");
  run_case(
    "NaN in the prescribed tension",
    good_scene,
    "--set \"Active law/Type=prescribed tension\" --set \"Active law/prescribed "
    "tension/Tension=sqrt(0.6-t)\"");
  run_case(
    "NaN in the BCS initial condition",
    good_scene,
    "--set \"Active law/Type=BCS\" --set \"Active law/BCS/Initial condition=0; sqrt(x-5)\"");
  run_case("time step that never reaches the end",
           good_scene,
           "--set \"Time/Time step=1e-300\"");
  run_case("relative tolerance of one",
           good_scene,
           "--set \"Nonlinear solver/Relative tolerance=1\"");
  // A valid scene that fails at run time writes into a folder of its own:
  // a run that passes its input checks replaces the results in its folder.
  run_case(
    "a load that inverts the elements",
    good_scene,
    "--set \"Boundary conditions/Pressure=50*t\" --set Output/Directory=results_inverting",
    true);
  // Nothing holds the body, or not in every direction: refused before the
  // results of the earlier run (in results/) are replaced.
  run_case("no support at all",
           good_scene,
           "--set \"Boundary conditions/Dirichlet=\"");
  run_case("a support in x only",
           good_scene,
           "--set \"Boundary conditions/Dirichlet=0: x\"");
  // A box of 20 x 10 x 10 micrometres: its forces are below the default
  // stopping tolerance, which would take the unloaded state as converged.
  run_case("a stopping tolerance above the forces of the scene",
           good_scene,
           "--set \"Mesh/Upper corner=2e-5, 1e-5, 1e-5\"");
  run_case("unknown override", good_scene, "--set Mesh/Colour=red");
  run_case("misspelt override", good_scene, "--set \"Time/Timestep=0.1\"");
  // A known entry (spaces around the slash) with a bad value: no hint.
  run_case("override out of range, spaced path",
           good_scene,
           "--set \"Time / Time step=-1\"");
  run_case("override out of range", good_scene, "--set \"Time/Time step=-1\"");
  // Command line.
  run_case("override without an entry", good_scene, "--set \"=5\"");
  run_case("override of blanks", good_scene, "--set \"   =\"");
  run_case("override with an empty entry name", good_scene, "--set \"Mesh/=\"");
  run_case("override with an empty subsection name",
           good_scene,
           "--set \"/Type=box\"");
  run_case("override in an unknown subsection",
           good_scene,
           "--set \"Meshes/Type=box\"");
  run_case("override without a value", good_scene, "--set Mesh/Type");
  deallog << "scene file is a directory: exit status "
          << run_sarcomere("results", output) << std::endl
          << output;
  deallog << "empty scene file name: exit status "
          << run_sarcomere("\"\"", output) << std::endl
          << output;

  // Expressions that are not finite, or use a variable they do not have.
  const std::string bc = "--set \"Boundary conditions/";
  run_case("NaN Dirichlet displacement in time",
           good_scene,
           bc + "Dirichlet displacement=0; 0; sqrt(-t)\"");
  run_case("NaN Dirichlet displacement on its boundary",
           good_scene,
           bc + "Dirichlet displacement=0; sqrt(x - 0.5); 0\"");
  run_case("NaN pressure", good_scene, bc + "Pressure=0.01*t*log(x - 2)\"");
  run_case("NaN initial condition",
           bcs,
           "--set \"Active law/BCS/Initial condition=0; sqrt(-1)\"");
  run_case("infinite depolarization time",
           bcs,
           "--set \"Activation/Depolarization time=1/x\"");
  run_case("time in a fibre expression",
           good_scene,
           "--set \"Fibres/Direction=t; 0; 0\"");

  // Fibres.
  run_case("infinite fibre",
           good_scene,
           "--set \"Fibres/Direction=1/0; 0; 0\"");
  run_case("NaN fibre",
           good_scene,
           "--set \"Fibres/Direction=1; sqrt(x - 0.25); 0\"");
  write_file("fibres_overflow.txt", "1e400 0 0\n");
  run_case(
    "fibre file with a number beyond double",
    good_scene,
    "--set Fibres/Source=file --set \"Fibres/File name=fibres_overflow.txt\"");
  write_file("fibres_nan.txt", "1 0 0\nnan 0 0\n");
  run_case(
    "fibre file with NaN",
    good_scene,
    "--set Fibres/Source=file --set \"Fibres/File name=fibres_nan.txt\"");
  write_file("fibres_cells.txt", "1 0 0\n0 0 0\n");
  run_case(
    "zero fibre in a per-cell file",
    good_scene,
    "--set Fibres/Source=file --set \"Fibres/File name=fibres_cells.txt\" "
    "--set \"Fibres/File data=per cell\"");
  {
    // Large but finite fibres give the same results as their unit
    // direction, from an expression and from a per-vertex file.
    const std::string tension =
      "--set \"Active law/Type=prescribed tension\" "
      "--set \"Active law/prescribed tension/Tension=0.05*t\" "
      "--set \"Output/Directory=results_fibres\" ";
    std::vector<std::string> statistics;
    std::string              big, unit;
    for (unsigned int v = 0; v < 12; ++v)
      {
        big += "1e300 1e300 0\n";
        unit += "1 1 0\n";
      }
    write_file("fibres_big.txt", big);
    write_file("fibres_unit.txt", unit);
    for (
      const std::string &fibres :
      {std::string("--set \"Fibres/Direction=1; 1; 0\""),
       std::string("--set \"Fibres/Direction=1e300; 1e300; 0\""),
       std::string(
         "--set Fibres/Source=file --set \"Fibres/File name=fibres_big.txt\""),
       std::string(
         "--set Fibres/Source=file --set \"Fibres/File name=fibres_unit.txt\"")})
      {
        std::filesystem::remove_all("results_fibres");
        const int status =
          run_sarcomere("case_good.prm " + tension + fibres, output);
        statistics.push_back(read_file("results_fibres/statistics.csv"));
        deallog << "large fibres (" << fibres << "): exit status " << status
                << std::endl;
      }
    deallog << "large fibres give the results of unit fibres: "
            << (statistics[1] == statistics[0] &&
                    statistics[2] == statistics[0] &&
                    statistics[3] == statistics[0] && !statistics[0].empty() ?
                  "yes" :
                  "NO")
            << std::endl;
  }

  // Meshes.
  const std::string gmsh =
    "--set Mesh/Type=gmsh --set \"Boundary conditions/Dirichlet=1: xyz\" "
    "--set \"Boundary conditions/Pressure boundary ids=2\" "
    "--set \"Output/Directory=results_gmsh\" ";
  write_file("two_hexahedra.msh", two_hexahedra(false));
  write_file("twisted.msh", two_hexahedra(true));
  deallog << "two good hexahedra: exit status "
          << run_sarcomere("case_good.prm " + gmsh +
                             "--set \"Mesh/File name=two_hexahedra.msh\"",
                           output)
          << std::endl;
  run_case("twisted hexahedron",
           good_scene,
           gmsh + "--set \"Mesh/File name=twisted.msh\"");
  // Meshes too large for the memory of any machine, refused with Mesh/Memory
  // check = error (the default warns and runs; tests/memory_check.cc).
  const std::string memory_error = "--set \"Mesh/Memory check=error\" ";
  run_case("box too large for the memory",
           good_scene,
           memory_error + "--set \"Mesh/Subdivisions=10000, 10000, 10000\"");
  run_case("refinements too many for the memory",
           good_scene,
           memory_error + "--set \"Mesh/Global refinements=8\"");
  run_case("ellipsoid too large for the memory",
           good_scene,
           memory_error + "--set \"Mesh/Type=truncated ellipsoid\" "
                          "--set \"Mesh/Ellipsoid transmural cells=64\" "
                          "--set \"Mesh/Ellipsoid surface refinements=6\"");
  run_case("Gmsh mesh refined beyond the memory",
           good_scene,
           gmsh + memory_error +
             "--set \"Mesh/File name=two_hexahedra.msh\" --set \"Mesh/Global "
             "refinements=8\"");

  // Boundary conditions and postprocessing.
  run_case("repeated Dirichlet boundary id",
           good_scene,
           bc + "Dirichlet=0: x; 0: yz\"");
  run_case("NaN point coordinate",
           good_scene,
           "--set \"Postprocessing/Points=tip: 1, nan, 0\"");
  run_case("repeated point label",
           good_scene,
           "--set \"Postprocessing/Points=tip: 1, 0, 0; tip: 1, 1, 1\"");
  write_file("depol_inf.txt", "0 0 0 0 0 0\n0 0 0 0 0 inf\n");
  run_case("depolarization file with inf",
           bcs,
           "--set \"Activation/Depolarization time file=depol_inf.txt\"");

  // The circulation and the spring-dashpot supports.
  const std::string windkessel = "--set \"Circulation/Model=windkessel\" ";
  run_case("windkessel without a cavity", good_scene, windkessel);
  const std::string cavity = windkessel +
                             "--set \"Cavities/Boundary ids=lv: 4\" " +
                             "--set \"Cavities/Base points=lv: 0, 0, -1\" ";
  run_case("zero compliance",
           good_scene,
           cavity + "--set \"Circulation/windkessel/Compliance=0\"");
  run_case("atrial pressure that is not an expression",
           good_scene,
           cavity + "--set \"Circulation/windkessel/Atrial pressure=1000 *\"");
  run_case("atrial pressure that is not finite",
           good_scene,
           cavity +
             "--set \"Circulation/windkessel/Atrial pressure=1 / (t - 0.5)\"");
  run_case("windkessel with two cavities",
           good_scene,
           windkessel + "--set \"Cavities/Boundary ids=lv: 4; rv: 5\"");
  const std::string loop = "--set \"Circulation/Model=closed loop\" ";
  run_case("closed loop without a cavity", good_scene, loop);
  run_case("closed loop with a cavity that is no ventricle",
           good_scene,
           loop + "--set \"Cavities/Boundary ids=la: 4\" " +
             "--set \"Cavities/Base points=la: 0, 0, -1\"");
  const std::string ventricle = loop +
                                "--set \"Cavities/Boundary ids=lv: 4\" " +
                                "--set \"Cavities/Base points=lv: 0, 0, -1\" ";
  run_case("closed loop with the valve resistances reversed",
           good_scene,
           ventricle +
             "--set \"Circulation/closed loop/Valves/Maximum resistance=1\"");
  run_case("closed loop whose atrium contracts longer than a beat",
           good_scene,
           ventricle + "--set \"Activation/Heart period=0.5\"");
  run_case("cavity without a name",
           good_scene,
           "--set \"Cavities/Boundary ids=4\"");
  run_case("cavity named twice",
           good_scene,
           "--set \"Cavities/Boundary ids=lv: 4; lv: 5\"");
  run_case("cavity boundary id that is not a number",
           good_scene,
           "--set \"Cavities/Boundary ids=lv: four\"");
  run_case("cavity boundary id not on the mesh",
           good_scene,
           "--set \"Cavities/Boundary ids=lv: 9\"");
  run_case("base point of an unknown cavity",
           good_scene,
           "--set \"Cavities/Boundary ids=lv: 4\" "
           "--set \"Cavities/Base points=rv: 0, 0, 1\"");
  run_case("base point with two coordinates",
           good_scene,
           "--set \"Cavities/Boundary ids=lv: 4\" "
           "--set \"Cavities/Base points=lv: 0, 1\"");
  run_case("prescribed pressures that do not match the cavities",
           good_scene,
           "--set \"Circulation/Model=prescribed pressure\" "
           "--set \"Cavities/Boundary ids=lv: 4; rv: 5\" "
           "--set \"Circulation/prescribed pressure/Pressure=t\"");
  run_case("Robin boundary id not on the mesh",
           good_scene,
           bc + "Robin normal boundary ids=9\"");

  deallog << "missing scene file: exit status "
          << run_sarcomere("no_such_scene.prm", output) << std::endl
          << output;
  deallog << "unknown option: exit status "
          << run_sarcomere("--frobnicate", output) << std::endl;

  // A load that is NaN between the times the scene check samples: the
  // steps that meet it fail (a NaN residual is never converged), the run
  // ends with an error, and no non-finite number reaches statistics.csv.
  run_case("pressure NaN between the sampled times",
           good_scene,
           "--quiet --set Output/Directory=nan_load "
           "--set \"Boundary conditions/Pressure=0.01*t + "
           "0*sqrt(abs(t-0.0501)-0.0002)\" "
           "--set \"Time/Time step=0.0005\" --set \"Time/End time=0.6\"");
  {
    const std::string rows = read_file("nan_load/statistics.csv");
    deallog << "statistics.csv rows up to the NaN load, none of them "
               "non-finite: "
            << (rows.size() > 0 && rows.find("nan") == std::string::npos &&
                    rows.find("inf") == std::string::npos ?
                  "yes" :
                  "NO")
            << std::endl;
  }

  deallog << "earlier statistics.csv intact: "
          << (std::filesystem::file_size("results/statistics.csv") ==
                  size_before ?
                "yes" :
                "NO")
          << std::endl;
}
