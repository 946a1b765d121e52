// The guards of the command line and the file readers: each bad case runs
// the sarcomere executable on a 2 x 1 x 1 box and must end with a non-zero
// exit and one clear message naming the file, line, option or entry, never
// a crash, an endless read or a file it did not write destroyed.
// --write-mesh writes only new .vtu files; XML and JSON nested too deep,
// include cycles and files that are not regular files are refused; VTU
// cell types, coincident points, boundary faces and XDMF data items are
// checked; no input file may sit in Output/Directory under a result's name.
#include <sarcomere/io/field_file.h>
#include <sarcomere/utilities/input.h>

#include <algorithm>
#include <filesystem>
#include <regex>
#include <sstream>
#include <vector>

#include "guard_files.h"
#include "tests.h"
#include <sys/stat.h>

namespace
{
  const std::string good_scene =
    "subsection Mesh\n  set Subdivisions = 2, 1, 1\nend\n"
    "subsection Finite element\n  set Polynomial degree = 1\nend\n"
    "subsection Boundary conditions\n  set Dirichlet = 0: xyz\n"
    "  set Pressure boundary ids = 4\n  set Pressure = 0.01*t\nend\n"
    "subsection Time\n  set Time step = 0.5\nend\n"
    "subsection Output\n  set Directory = results\n  set Print timing = false\nend\n";

  // Runs the shell command `command`; returns its exit status (-1 if it
  // did not exit) and its output in `output`.
  int
  shell(const std::string &command, std::string &output)
  {
    output.clear();
    FILE                 *pipe = popen(command.c_str(), "r");
    std::array<char, 512> buffer;
    while (pipe != nullptr && fgets(buffer.data(), buffer.size(), pipe))
      output += buffer.data();
    const int code = pipe != nullptr ? pclose(pipe) : -1;
    return WIFEXITED(code) ? WEXITSTATUS(code) : -1;
  }

  // Runs sarcomere with `arguments` (for at most 20 s: a blocked read
  // would hang the test; exit status 124) and logs its exit status and
  // output.
  int
  run(const std::string &name, const std::string &arguments)
  {
    std::string output;
    const int status = shell("timeout 20 " + std::string(SARCOMERE_EXECUTABLE) +
                               " " + arguments + " 2>&1",
                             output);
    output =
      replace_all(output, std::filesystem::current_path().string() + "/", "");
    deallog << name << ": exit status " << status << std::endl;
    if (!output.empty())
      deallog << Utilities::trim(output) << std::endl;
    return status;
  }

  int
  run_case(const std::string &name,
           const std::string &scene,
           const std::string &extra = "")
  {
    write_file("case.prm", scene);
    return run(name, "case.prm " + extra);
  }
} // namespace

int
main()
{
  LogInitializer log;
  write_file("case_good.prm", good_scene);
  std::string ignored; // the output of runs whose exit status is enough

  // --write-mesh: a new .vtu file only.
  {
    write_file("case.prm", good_scene);
    const std::string scene = read_file("case.prm");
    run("the scene as --write-mesh target", "case.prm --write-mesh case.prm");
    deallog << "scene unchanged: "
            << (read_file("case.prm") == scene ? "yes" : "NO") << std::endl;
    run("a device as --write-mesh target", "case.prm --write-mesh /dev/null");
    struct stat status;
    deallog << "/dev/null still a device: "
            << (::stat("/dev/null", &status) == 0 && S_ISCHR(status.st_mode) ?
                  "yes" :
                  "NO")
            << std::endl;
    write_file("old.vtu", "mine\n");
    run("an existing --write-mesh target", "case.prm --write-mesh old.vtu");
    deallog << "old.vtu unchanged: "
            << (read_file("old.vtu") == "mine\n" ? "yes" : "NO") << std::endl;
    std::filesystem::remove("dangling.vtu");
    std::filesystem::create_symlink("nowhere.vtu", "dangling.vtu");
    run("a symbolic link as --write-mesh target",
        "case.prm --write-mesh dangling.vtu");
    deallog << "nowhere.vtu created: "
            << (std::filesystem::exists("nowhere.vtu") ? "YES" : "no")
            << std::endl;
    run("a --write-mesh target that is not .vtu",
        "case.prm --write-mesh mesh.txt");
    std::filesystem::remove("new.vtu");
    run("a new --write-mesh target", "case.prm --write-mesh new.vtu");
    deallog << "new.vtu written: "
            << (read_file("new.vtu").rfind("<?xml", 0) == 0 ? "yes" : "NO")
            << std::endl;
    run("the mesh file as --write-mesh target",
        "case.prm " + mesh_file + "new.vtu\" --write-mesh new.vtu");
  }

  // XML and JSON nested too deep for the recursive parsers.
  {
    std::string deep_vtu = vtu({}, {});
    deep_vtu.insert(deep_vtu.find("<Points>"), nest("<a>", "</a>", 200000));
    write_file("deep.vtu", deep_vtu);
    run_case("VTU mesh nested 200,000 deep",
             good_scene,
             mesh_file + "deep.vtu\"");
    write_file("deep.xdmf",
               "<Xdmf><Domain>" +
                 nest("<Grid GridType=\"Collection\">", "</Grid>", 100000) +
                 "</Domain></Xdmf>\n");
    run_case("XDMF of nested collections",
             good_scene,
             mesh_file + "deep.xdmf\"");
    write_file("deep.xml",
               "<?xml version=\"1.0\"?>\n<ParameterHandler>" +
                 nest("<Mesh>", "</Mesh>", 200000) + "</ParameterHandler>\n");
    run("XML scene nested 200,000 deep", "deep.xml");
    write_file("deep.json", nest("{\"a\": [", "]}", 200000));
    run("JSON scene nested 200,000 deep", "deep.json");
    // The parser ends a '<!' node that is no DOCTYPE at its first '>'; a
    // scan that looked for a bracket there did not see the nest.
    std::string hidden = vtu({}, {});
    hidden.insert(hidden.find("<Points>"),
                  "<!x [>" + nest("<a>", "</a>", 200000).insert(600000, "]>"));
    write_file("hidden.vtu", hidden);
    run_case("VTU mesh nested 200,000 deep after '<!x [>'",
             good_scene,
             mesh_file + "hidden.vtu\"");
    write_file("hidden.xml",
               "<?xml version=\"1.0\"?>\n<ParameterHandler><!x [>" +
                 nest("<Mesh>", "</Mesh>", 200000).insert(1200000, "]>") +
                 "</ParameterHandler>\n");
    run("XML scene nested 200,000 deep after '<!x [>'", "hidden.xml");
  }

  // Scenes that include files.
  {
    run_case("a scene that includes itself", good_scene + "include case.prm\n");
    write_file("a.prm", good_scene + "include b.prm\n");
    write_file("b.prm", "# b\n\ninclude  a.prm # back\n");
    run("two scenes that include each other", "a.prm");
    std::filesystem::create_directories("a_folder");
    run_case("a scene that includes a directory",
             good_scene + "include a_folder\n");
    run_case("a scene that includes /dev/zero",
             good_scene + "include /dev/zero\n");
    for (unsigned int k = 0; k < 100; ++k)
      write_file("chain" + std::to_string(k) + ".prm",
                 "include chain" + std::to_string(k + 1) + ".prm\n");
    write_file("chain100.prm", good_scene);
    run("a chain of 100 includes", "chain0.prm");
    run_case("a scene that includes a missing file",
             good_scene + "subsection Mesh\n  include no_such.prm\nend\n");
    write_file("time.prm", "subsection Time\n  set End time = 0.5\nend\n");
    write_file("case.prm", good_scene + "include time.prm\ninclude time.prm\n");
    deallog << "a scene that includes a file twice: exit status "
            << run_sarcomere("case.prm --set Output/Directory=results_include",
                             ignored)
            << std::endl;
  }

  // Scene files that are no scene files.
  write_file("case.txt", good_scene);
  run("a scene named case.txt", "case.txt");
  run("/dev/null as the scene", "/dev/null");
  write_file("bad_value.json",
             "{\"Time\": {\"Time step\": {\"value\": \"fast\"}}}\n");
  run("a JSON scene with a bad value", "bad_value.json");

  // VTU meshes: cell types, coincident points, boundary faces.
  {
    const std::string runs = "--set Output/Directory=results_vtu ";
    std::filesystem::remove_all("results_vtu");
    deallog << "the generated box: exit status "
            << run_sarcomere("case_good.prm " + runs, ignored) << std::endl;
    const std::string generated = read_file("results_vtu/statistics.csv");
    // box_cells() sets box_points: call it first.
    const auto write_mesh = [&](const std::string       &file,
                                const std::vector<Cell> &cells) {
      write_file(file, vtu(box_points, cells));
    };
    write_mesh("box.vtu", box_cells(false));
    std::filesystem::remove_all("results_vtu");
    deallog << "the box as a VTU mesh: exit status "
            << run_sarcomere("case_good.prm " + runs + mesh_file + "box.vtu\"",
                             ignored)
            << std::endl;
    const std::string connected = read_file("results_vtu/statistics.csv");
    deallog << "the VTU box gives the results of the generated box: "
            << (connected == generated && !connected.empty() ? "yes" : "NO")
            << std::endl;
    write_mesh("loose.vtu", box_cells(true));
    std::filesystem::remove_all("results_vtu");
    deallog << "the box as loose cells (no shared points): exit status "
            << run_sarcomere("case_good.prm " + runs + mesh_file +
                               "loose.vtu\"",
                             ignored)
            << std::endl;
    deallog << "loose cells are merged, same results as the connected box: "
            << (read_file("results_vtu/statistics.csv") == connected &&
                    !connected.empty() ?
                  "yes" :
                  "NO")
            << std::endl;
    for (const std::string type : {"nan", "1e300", "42", "12.5", "-12"})
      {
        write_mesh("type.vtu", box_cells(false, type));
        run_case("a cell of type " + type,
                 good_scene,
                 mesh_file + "type.vtu\"");
      }
    for (const auto &[type, n_points] :
         {std::pair<std::string, unsigned int>{"13", 6}, {"14", 5}})
      {
        auto cells = box_cells(false);
        Cell extra{type, {}};
        for (unsigned int v = 0; v < n_points; ++v)
          extra.points.push_back(v);
        cells.push_back(extra);
        write_mesh("extra.vtu", cells);
        run_case("a cell of type " + type + " beside the hexahedra",
                 good_scene,
                 mesh_file + "extra.vtu\"");
      }
    {
      auto cells = box_cells(false);
      cells.push_back(cells[0]);
      write_mesh("twice.vtu", cells);
      run_case("a hexahedron twice", good_scene, mesh_file + "twice.vtu\"");
      cells = box_cells(false);
      cells.push_back({"9", {0, 1, 7, 6}, 2}); // a diagonal section
      write_mesh("stray_face.vtu", cells);
      run_case("a quadrilateral that is no face",
               good_scene,
               mesh_file + "stray_face.vtu\"");
      cells = box_cells(false);
      cells.push_back({"5", {0, 1, 2}, 2});
      write_mesh("stray_triangle.vtu", cells);
      run_case("a triangle that is no face",
               good_scene,
               mesh_file + "stray_triangle.vtu\"");
      cells = box_cells(false);
      cells.push_back({"9", {0, 1, 2}, 2});
      write_mesh("short_face.vtu", cells);
      run_case("a quadrilateral of three points",
               good_scene,
               mesh_file + "short_face.vtu\"");
    }
    // Coincident points of a field file with different values.
    box_cells(false);
    std::vector<std::array<double, 3>> fibres(box_points.size(),
                                              {{1., 0., 0.}});
    auto                               points = box_points;
    points.push_back(points[4]);
    fibres.push_back({{0., 1., 0.}});
    write_file("fibres_conflict.vtu", vtu(points, {}, fibres));
    run_case("coincident field points with different values",
             good_scene,
             "--set Fibres/Source=file --set \"Fibres/File "
             "name=fibres_conflict.vtu\"");
    fibres.back() = fibres.front();
    write_file("fibres_agree.vtu", vtu(points, {}, fibres));
    deallog << "coincident field points with equal values: exit status "
            << run_sarcomere("case_good.prm " + runs +
                               "--set Fibres/Source=file --set \"Fibres/File "
                               "name=fibres_agree.vtu\"",
                             ignored)
            << std::endl;
    {
      // A third hexahedron apart from the box: nothing holds it.
      auto                      cells = box_cells(false);
      std::vector<unsigned int> apart;
      for (unsigned int p = 0; p < 8; ++p)
        {
          auto x = box_points[cells[0].points[p]];
          x[0] += 3;
          box_points.push_back(x);
          apart.push_back(box_points.size() - 1);
        }
      cells.push_back({"12", apart});
      // Its faces carry an id the scene does not name (unlisted, they
      // would take id 0, which Dirichlet = 0: xyz holds).
      for (const auto &face :
           std::vector<std::array<unsigned int, 4>>{{0, 1, 2, 3},
                                                    {4, 5, 6, 7},
                                                    {0, 1, 5, 4},
                                                    {1, 2, 6, 5},
                                                    {2, 3, 7, 6},
                                                    {3, 0, 4, 7}})
        cells.push_back(
          {"9",
           {apart[face[0]], apart[face[1]], apart[face[2]], apart[face[3]]},
           6});
      write_mesh("apart.vtu", cells);
      run_case("a part of the mesh that nothing holds",
               good_scene,
               mesh_file + "apart.vtu\"");
    }
    {
      auto       cells = box_cells(false);
      const auto face  = std::find_if(cells.begin(), cells.end(), [](auto &c) {
        return c.type == "9";
      });
      cells.push_back(*face);
      cells.back().boundary_id = face->boundary_id + 5;
      write_mesh("two_ids.vtu", cells);
      run_case("a face listed twice with two boundary ids",
               good_scene,
               mesh_file + "two_ids.vtu\"");
    }
    {
      // The second hexahedron listed top first: mirrored, as the Gmsh
      // reader reorients it, so does the VTU reader.
      auto  cells  = box_cells(false);
      auto &points = cells[1].points;
      std::rotate(points.begin(), points.begin() + 4, points.end());
      write_mesh("mirrored.vtu", cells);
      std::filesystem::remove_all("results_vtu");
      deallog << "a mirrored hexahedron: exit status "
              << run_sarcomere("case_good.prm " + runs + mesh_file +
                                 "mirrored.vtu\"",
                               ignored)
              << ", the results of the box: "
              << (read_file("results_vtu/statistics.csv") == connected ? "yes" :
                                                                         "NO")
              << std::endl;
    }
    {
      // A checkpoint records a digest of the mesh file: changed in place,
      // the file makes another scene.
      write_mesh("resumed.vtu", box_cells(false));
      const std::string resumed = "case_good.prm --set Output/Directory="
                                  "results_resumed --set \"Output/Checkpoint "
                                  "interval=1\" " +
                                  mesh_file + "resumed.vtu\"";
      std::filesystem::remove_all("results_resumed");
      run_sarcomere(resumed, ignored);
      const auto cells  = box_cells(false);
      auto       longer = box_points;
      for (auto &x : longer)
        x[0] *= 2;
      write_file("resumed.vtu", vtu(longer, cells));
      run("resume after the mesh file changed",
          resumed + " --resume --set \"Time/End time=2\"");
    }
    write_file("huge.vtu",
               std::regex_replace(vtu(box_points, box_cells(false)),
                                  std::regex("NumberOfPoints=\"[0-9]+\""),
                                  "NumberOfPoints=\"18446744073709551615\""));
    run_case("NumberOfPoints 2^64 - 1", good_scene, mesh_file + "huge.vtu\"");
    write_file("large.vtu",
               std::regex_replace(vtu(box_points, box_cells(false)),
                                  std::regex("NumberOfPoints=\"[0-9]+\""),
                                  "NumberOfPoints=\"100000000000\""));
    run_case("NumberOfPoints beyond the file",
             good_scene,
             mesh_file + "large.vtu\"");
  }

  // XDMF data items.
  {
    box_cells(false);
    std::string         geometry, topology, first_hexahedron;
    std::vector<double> by_coordinate; // shape (3, N)
    for (const auto &p : box_points)
      geometry += std::to_string(p[0]) + ' ' + std::to_string(p[1]) + ' ' +
                  std::to_string(p[2]) + '\n';
    for (unsigned int d = 0; d < 3; ++d)
      for (const auto &p : box_points)
        by_coordinate.push_back(p[d]);
    for (const Cell &c : box_cells(false))
      if (c.type == "12")
        {
          if (topology.empty())
            for (const unsigned int v : c.points)
              first_hexahedron += std::to_string(v) + ' ';
          for (const unsigned int v : c.points)
            topology += std::to_string(v) + ' ';
        }
    const std::string n_points = std::to_string(box_points.size());
    write_file("box.xdmf", xdmf(n_points + " 3", geometry, "2 8", topology));
    run_case("the box as an XDMF mesh (no boundary ids: an error later)",
             good_scene,
             mesh_file + "box.xdmf\"");
    write_h5("transposed.h5",
             "/geometry",
             {3, box_points.size()},
             by_coordinate);
    write_file(
      "transposed.xdmf",
      xdmf(n_points + " 3", "transposed.h5:/geometry", "2 8", topology, true));
    run_case("an HDF5 dataset (3, N) declared N 3",
             good_scene,
             mesh_file + "transposed.xdmf\"");
    write_file("fractional.xdmf",
               xdmf(n_points + " 3",
                    geometry,
                    "2 8",
                    std::regex_replace(topology, std::regex("^0 "), "0.5 ")));
    run_case("a fractional point index",
             good_scene,
             mesh_file + "fractional.xdmf\"");
    write_file("wrapping.xdmf",
               xdmf("4294967296 4294967296", "", "2 8", topology));
    run_case("Dimensions whose product wraps around 2^64",
             good_scene,
             mesh_file + "wrapping.xdmf\"");
    write_file(
      "twice.xdmf",
      xdmf(n_points + " 3", geometry, "3 8", topology + first_hexahedron));
    run_case("a hexahedron twice in an XDMF",
             good_scene,
             mesh_file + "twice.xdmf\"");

    // HDF5 prints its own errors again after the reader's calls.
    write_file(
      "no_dataset.xdmf",
      xdmf(n_points + " 3", "transposed.h5:/none", "2 8", topology, true));
    H5E_auto2_t function = nullptr;
    void       *data     = nullptr;
    H5Eget_auto2(H5E_DEFAULT, &function, &data);
    const bool printing_before = function != nullptr;
    try
      {
        sarcomere::read_field_file("no_dataset.xdmf");
      }
    catch (const std::exception &exc)
      {
        deallog << "in process: " << sarcomere::error_message(exc) << std::endl;
      }
    H5Eget_auto2(H5E_DEFAULT, &function, &data);
    deallog << "HDF5 prints its errors before the reader: "
            << (printing_before ? "yes" : "no")
            << ", after it: " << (function != nullptr ? "yes" : "NO")
            << std::endl;
  }

  // FIFOs as inputs: refused, never read (a read would block).
  {
    for (const std::string fifo :
         {"fifo.prm", "fifo.msh", "fifo.txt", "fifo.xdmf", "fifo.h5"})
      {
        std::filesystem::remove(fifo);
        ::mkfifo(fifo.c_str(), 0644);
      }
    run("a FIFO as the scene", "fifo.prm");
    run_case("a FIFO as the Gmsh mesh",
             good_scene,
             "--set Mesh/Type=gmsh --set \"Mesh/File name=fifo.msh\"");
    run_case("a FIFO as the fibre file",
             good_scene,
             "--set Fibres/Source=file --set \"Fibres/File name=fifo.txt\"");
    run_case("a FIFO as the depolarization time file",
             good_scene,
             "--set \"Active law/Type=BCS\" --set \"Activation/"
             "Depolarization time file=fifo.txt\"");
    // The message names the entry (an .xdmf) and says FIFO (its HDF5).
    run_case("a FIFO as an XDMF depolarization time file",
             good_scene,
             "--set \"Active law/Type=BCS\" --set \"Activation/"
             "Depolarization time file=fifo.xdmf\"");
    write_file(
      "h5_fifo.xdmf",
      xdmf("12 3", "fifo.h5:/geometry", "2 8", "0 1 2 3 4 5 6 7", true));
    run_case("an XDMF mesh whose HDF5 file is a FIFO",
             good_scene,
             mesh_file + "h5_fifo.xdmf\"");
  }

  // An input file inside Output/Directory under the name of a result: the
  // run would delete or overwrite what it reads.
  {
    std::filesystem::create_directories("results_inputs");
    write_file("results_inputs/solution-00007.vtu", "not read");
    run_case("a depolarization time file named as a result in the output "
             "folder",
             good_scene,
             "--set \"Active law/Type=BCS\" --set \"Activation/"
             "Depolarization time file=results_inputs/solution-00007.vtu\" "
             "--set Output/Directory=results_inputs");
    write_file("results_inputs/parameters.prm", good_scene);
    run("the scene as results_inputs/parameters.prm, writing there",
        "results_inputs/parameters.prm --set Output/Directory=results_inputs");
    deallog << "both files kept: "
            << (read_file("results_inputs/solution-00007.vtu") == "not read" &&
                    read_file("results_inputs/parameters.prm") == good_scene ?
                  "yes" :
                  "NO")
            << std::endl;
    // A user's files whose names only look like results: kept by the run's
    // clean-up, which removes the names it writes and no others.
    const std::vector<std::string> look_alike = {"solution-mine.vtu",
                                                 "statistics.csv.tmp.notes.txt",
                                                 "parameters.prm.tmp.old",
                                                 "checkpoint-final.bin"};
    for (const std::string &file : look_alike)
      write_file("results_inputs/" + file, "mine\n");
    write_file("results_inputs/solution-00099.vtu", "an old result\n");
    deallog
      << "a run into a folder with look-alike names: exit status "
      << run_sarcomere("case_good.prm --set Output/Directory=results_inputs",
                       ignored);
    bool kept = true;
    for (const std::string &file : look_alike)
      kept = kept && read_file("results_inputs/" + file) == "mine\n";
    deallog << ", the user's files kept: " << (kept ? "yes" : "NO")
            << ", the old result removed: "
            << (std::filesystem::exists("results_inputs/solution-00099.vtu") ?
                  "NO" :
                  "yes")
            << std::endl;
  }

  // Labels of Postprocessing/Points name CSV columns.
  for (const std::string label : {"a,b", "a\"b", "a\nb"})
    run_case("the point label " + label,
             good_scene,
             "--set 'Postprocessing/Points=" + label + ": 1, 0, 0'");

  // The lock file of Output/Directory: never through a link.
  {
    std::filesystem::create_directories("results_lock");
    std::filesystem::remove("results_lock/.sarcomere.lock");
    std::filesystem::remove("planted");
    std::filesystem::create_symlink("../planted",
                                    "results_lock/.sarcomere.lock");
    run_case("a symbolic link as the lock file",
             good_scene,
             "--set Output/Directory=results_lock");
    deallog << "planted file created: "
            << (std::filesystem::exists("planted") ? "YES" : "no") << std::endl;
    std::filesystem::remove("results_lock/.sarcomere.lock");
    ::mkfifo("results_lock/.sarcomere.lock", 0644);
    run_case("a FIFO as the lock file",
             good_scene,
             "--set Output/Directory=results_lock");
  }

  run_case("KINSOL with at most 0 iterations",
           good_scene,
           "--set \"Nonlinear solver/KINSOL/Maximum number of nonlinear "
           "iterations=0\"");

  // The direct solver out of memory (an address space of 1.3 GB, which
  // the factorisation of 47,000 DoFs exceeds): one error that ends the run,
  // not failed steps halved until MUMPS aborts the process.
  {
    const std::string command =
      "ulimit -v 1300000; timeout 180 " + std::string(SARCOMERE_EXECUTABLE) +
      " case_good.prm --set \"Mesh/Subdivisions=24, 24, 24\" --set "
      "\"Linear solver/Type=direct\" --set Output/Directory=results_memory "
      "2>&1";
    std::string output;
    const int   status = shell(command, output);
    deallog << "the direct solver out of memory: exit status " << status
            << ", the error says so: "
            << (output.find("sarcomere: error: out of memory in the direct "
                            "solver") != std::string::npos ?
                  "yes" :
                  "NO")
            << ", steps retried: "
            << (output.find("halving the step") != std::string::npos ? "YES" :
                                                                       "no")
            << std::endl;
  }
}
