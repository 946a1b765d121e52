// sarcomere: active contraction of heart muscle.
//   [mpirun -np N] sarcomere scene.prm [--set "Subsection/Entry=value"]...
#include <deal.II/base/mpi.h>
#include <deal.II/base/multithread_info.h>

#include <sarcomere/io/mesh_export.h>
#include <sarcomere/output/run_directory.h>
#include <sarcomere/scene.h>
#include <sarcomere/solver/solid.h>
#include <sarcomere/utilities/input_files.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <new>
#include <sstream>

namespace
{
  const char *usage =
    "usage: [mpirun -np N] sarcomere SCENE.prm [--set "
    "\"Subsection/Entry=value\"]...\n"
    "       sarcomere SCENE.prm --resume [--set ...]\n"
    "       sarcomere SCENE.prm --quiet [--set ...]\n"
    "       sarcomere --print-parameters\n"
    "       sarcomere --write-parameters FILE.prm\n"
    "       sarcomere --help | --version\n"
    "\n"
    "Solves the finite-strain mechanics of the scene (quasi-static or with\n"
    "inertia, Time integration/Scheme) and writes\n"
    "VTU files, solution.pvd and statistics.csv into Output/Directory.\n"
    "  --set S/E=V         override an entry of the scene (repeatable)\n"
    "  --resume            continue from the newest checkpoint in\n"
    "                      Output/Directory (Output/Checkpoint interval)\n"
    "  --quiet             no line per step: only errors and the summary\n"
    "  --version           print the version of sarcomere and of deal.II\n"
    "  --print-parameters  print every entry with its default, pattern and\n"
    "                      documentation\n"
    "  --write-mesh F.vtu  write the scene's mesh, fibres, sheets, Td and\n"
    "                      APD to the new file F.vtu and exit (an existing\n"
    "                      F.vtu is never overwritten; doc/inputs.md)\n"
    "  --write-parameters FILE\n"
    "                      write a scene file with every entry at its\n"
    "                      default and its documentation as comments (an\n"
    "                      existing FILE is never overwritten)\n";

  // A complete scene to start from: every entry with its default, the
  // documentation as comments. Refuses an existing `file` ("x": create
  // only), and removes what it wrote if the write fails.
  void
  write_parameters(const std::string &file)
  {
    using namespace sarcomere;
    ParameterHandler prm;
    Scene().declare_parameters(prm);
    std::ostringstream text;
    text << "# A sarcomere scene: every entry with its default value and its\n"
            "# documentation; change what the scene needs, delete the rest.\n";
    prm.print_parameters(text, ParameterHandler::PRM);
    AssertThrow(!file.empty(),
                ExcMessage("--write-parameters needs a file name."));
    std::FILE *out = std::fopen(file.c_str(), "wx");
    AssertThrow(out != nullptr,
                ExcMessage("--write-parameters: cannot create " + file + ": " +
                           (errno == EEXIST ?
                              std::string("the file exists (it is never "
                                          "overwritten; choose another name)") :
                              std::string(std::strerror(errno))) +
                           "."));
    const std::string content = text.str();
    const bool        written =
      std::fwrite(content.data(), 1, content.size(), out) == content.size();
    const bool closed = std::fclose(out) == 0;
    if (!written || !closed)
      {
        std::remove(file.c_str());
        AssertThrow(false,
                    ExcMessage("--write-parameters: cannot write " + file +
                               " (is the disk full?)."));
      }
  }

  // Refuses a --write-mesh target that is not a new .vtu file: whatever
  // the path names already (a file of any kind, one of the run's own
  // `inputs`, a link, a device) is never replaced.
  void
  check_mesh_target(
    const std::string                                      &file,
    const std::vector<std::pair<std::string, std::string>> &inputs)
  {
    using namespace sarcomere;
    const std::string option = "--write-mesh " + file;
    AssertThrow(!file.empty(), ExcMessage("--write-mesh needs a file name."));
    const auto extension = [&]() {
      AssertThrow(file_extension(file) == ".vtu",
                  ExcMessage(option +
                             ": the mesh is written as VTK XML (.vtu) only; "
                             "name a .vtu file."));
    };
    std::error_code code;
    const auto      status = std::filesystem::symlink_status(file, code);
    if (!std::filesystem::exists(status))
      return extension();
    for (const auto &[input, what] : inputs)
      AssertThrow(input.empty() || !std::filesystem::exists(input, code) ||
                    !std::filesystem::equivalent(file, input, code),
                  ExcMessage(option + ": that is " + what +
                             " of this run; it is never overwritten (choose "
                             "another name)."));
    AssertThrow(std::filesystem::is_regular_file(status),
                ExcMessage(option + ": that " +
                           (std::filesystem::is_symlink(status) ?
                              "is a symbolic link" :
                            std::filesystem::is_directory(status) ?
                              "is a directory" :
                              "exists and is not a regular file") +
                           "; it is never replaced (choose another name)."));
    AssertThrow(false,
                ExcMessage(option +
                           ": the file exists; it is never overwritten "
                           "(choose another name)."));
  }
} // namespace

int
main(int argc, char **argv)
{
  using namespace sarcomere;
  // A failed deal.II assertion (Debug builds: also a KINSOL failure) throws
  // instead of aborting: it is reported as an error, or as a step that did
  // not converge.
  deal_II_exceptions::disable_abort_on_exception();
  // The command line and the scene first: input errors need no MPI.
  Scene       scene;
  bool        resume = false;
  bool        quiet  = false;
  std::string mesh_file; // --write-mesh
  bool        write_mesh = false;
  try
    {
      std::string              scene_file;
      bool                     have_scene = false;
      std::vector<std::string> overrides;
      for (int i = 1; i < argc; ++i)
        {
          const std::string arg = argv[i];
          if (arg == "--help" || arg == "-h")
            {
              std::cout << usage;
              return 0;
            }
          else if (arg == "--version")
            {
              std::cout << "sarcomere " << SARCOMERE_VERSION << " (deal.II "
                        << DEAL_II_PACKAGE_VERSION << ")" << std::endl;
              return 0;
            }
          else if (arg == "--print-parameters")
            {
              ParameterHandler prm;
              scene.declare_parameters(prm);
              prm.print_parameters(std::cout, ParameterHandler::Text);
              return 0;
            }
          else if (arg == "--set")
            {
              if (i + 1 >= argc)
                throw std::runtime_error("--set needs an argument "
                                         "'Subsection/Entry=value'.");
              overrides.emplace_back(argv[++i]);
            }
          else if (arg == "--resume")
            resume = true;
          else if (arg == "--write-mesh")
            {
              if (i + 1 >= argc)
                throw std::runtime_error("--write-mesh needs a file name.");
              mesh_file  = argv[++i];
              write_mesh = true;
            }
          else if (arg == "--quiet")
            quiet = true;
          else if (arg == "--write-parameters")
            {
              if (i + 1 >= argc)
                throw std::runtime_error("--write-parameters needs a file "
                                         "name.");
              write_parameters(argv[++i]);
              return 0;
            }
          else if (arg.rfind("--set=", 0) == 0)
            overrides.emplace_back(arg.substr(6));
          else if (!arg.empty() && arg[0] == '-')
            throw std::runtime_error("unknown option '" + arg + "'.\n" + usage);
          else if (!have_scene)
            {
              scene_file = arg;
              have_scene = true;
            }
          else
            throw std::runtime_error("more than one scene file given.\n" +
                                     std::string(usage));
        }
      if (!have_scene)
        {
          std::cerr << usage;
          return 2;
        }
      const std::vector<std::string> scene_files =
        check_scene_files(scene_file);
      if (file_extension(scene_file) != ".prm")
        {
          Scene            probe; // whose entries may be set and dropped
          ParameterHandler prm;
          probe.declare_parameters(prm);
          check_structured_scene(scene_file, prm);
        }
      scene.read(scene_file, overrides);
      // A FIFO as the mesh would block the Gmsh reader (the readers of
      // .vtu, .xdmf and text field files check for themselves).
      if (scene.mesh.type == "gmsh" || scene.mesh.type == "file")
        require_regular_file(scene.mesh.file_name, "Mesh/File name");
      // The files this run reads, and what each one is.
      std::vector<std::pair<std::string, std::string>> inputs = {
        {scene_files[0], "the scene file"}};
      for (const auto &[what, path] : scene.data_files())
        inputs.emplace_back(path, what);
      for (std::size_t i = 1; i < scene_files.size(); ++i)
        inputs.emplace_back(scene_files[i], "a file the scene includes");
      if (write_mesh)
        check_mesh_target(mesh_file, inputs);
      else
        check_inputs_outside_results(scene.output.directory, inputs);
    }
  catch (const std::exception &exc)
    {
      std::cerr << "sarcomere: error: " << error_message(exc) << std::endl;
      return 1;
    }

  // Started without mpirun, OpenMPI would launch a daemon for the single
  // process; it needs none.
  if (std::getenv("OMPI_COMM_WORLD_SIZE") == nullptr)
    setenv("OMPI_MCA_ess_singleton_isolated", "true", 0);
  // Threads share the cores of a node among the MPI ranks on it.
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv);
  const unsigned int rank    = Utilities::MPI::this_mpi_process(MPI_COMM_WORLD);
  const unsigned int n_ranks = Utilities::MPI::n_mpi_processes(MPI_COMM_WORLD);
  // An error on one rank ends every rank: the others may wait for it in a
  // collective call.
  const auto fail = [&](const std::string &message) {
    if (rank == 0 || n_ranks == 1)
      std::cerr << "sarcomere: error: " << message << std::endl;
    else
      std::cerr << "sarcomere (rank " << rank << "): error: " << message
                << std::endl;
    if (n_ranks > 1)
      MPI_Abort(MPI_COMM_WORLD, 1);
    return 1;
  };
  try
    {
      if (write_mesh)
        {
          if (rank == 0)
            export_mesh(scene, mesh_file);
          return 0;
        }
      Solid solid(scene);
      solid.set_quiet(quiet);
      solid.setup();
      solid.run(resume);
    }
  catch (const std::bad_alloc &)
    {
      return fail("out of memory: the mesh or the linear solver needs more "
                  "memory than this machine can give. Use a coarser mesh "
                  "(Mesh/Subdivisions, Mesh/Global refinements, or a coarser "
                  "Mesh/File name), a lower Finite element/Polynomial degree, "
                  "or Linear solver/Type = iterative.");
    }
  catch (const std::exception &exc)
    {
      return fail(error_message(exc));
    }
  return 0;
}
