#include <deal.II/base/exceptions.h>

#include <deal.II/base/utilities.h>

#include <sarcomere/scene.h>
#include <sarcomere/utilities/mpi_job.h>
#include <sarcomere/utilities/parameter_hints.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

namespace sarcomere
{
  void
  Scene::declare_parameters(ParameterHandler &prm)
  {
    MeshParameters::declare_parameters(prm);
    FiniteElementParameters::declare_parameters(prm);
    Material::declare_parameters(prm);
    FibreParameters::declare_parameters(prm);
    declare_active_law_parameters(prm);
    ActivationParameters::declare_parameters(prm);
    BoundaryConditionParameters::declare_parameters(prm);
    declare_cavity_parameters(prm);
    declare_coupling_parameters(prm);
    TimeParameters::declare_parameters(prm);
    TimeIntegrationParameters::declare_parameters(prm);
    nonlinear_solver.declare_parameters(prm);
    LinearSolverParameters::declare_parameters(prm);
    OutputParameters::declare_parameters(prm);
  }

  void
  Scene::parse_parameters(ParameterHandler &prm)
  {
    mesh.parse_parameters(prm, directory);
    finite_element.parse_parameters(prm);
    materials.parse_parameters(prm);
    fibres.parse_parameters(prm, directory);
    active_law = create_active_law(prm, active_law_name);
    activation.parse_parameters(prm, directory);
    boundary_conditions.parse_parameters(prm, directory);
    cavities = parse_cavity_parameters(prm);
    coupling = create_coupling(prm, coupling_name);
    time.parse_parameters(prm);
    time_integration.parse_parameters(prm);
    AssertThrow(time_integration.dynamic() == (materials.density > 0),
                ExcMessage(
                  time_integration.dynamic() ?
                    "The dynamic Time integration/Scheme needs "
                    "Materials/Density > 0." :
                    "Materials/Density > 0 needs a dynamic Time "
                    "integration/Scheme (generalized-alpha, newmark or "
                    "bdf2): the quasi-static scheme has no inertia."));
    boundary_conditions.set_run_time(time.end_time, time.time_step);
    if (coupling)
      {
        std::vector<std::string> names;
        for (const Cavity &cavity : cavities)
          names.push_back(cavity.name);
        try
          {
            coupling->check_inputs(names, boundary_conditions.check_times);
          }
        catch (const std::exception &exc)
          {
            AssertThrow(false, ExcMessage(error_message(exc)));
          }
      }
    nonlinear_solver.parse_parameters(prm);
    linear_solver.parse_parameters(prm);
    output.parse_parameters(prm);

    // Check a generated mesh against the memory before anything is
    // allocated (a mesh file is checked when it has been read), counting
    // every rank of the job (MPI is not started yet).
    mesh.finite_element_degree = finite_element.degree;
    mesh.n_mpi_ranks           = mpi_job_size();
    // Type = automatic turns iterative long before the direct solver's
    // fill-in outgrows the memory.
    mesh.direct_solver = linear_solver.type == LinearSolverType::direct;
    mesh.check_memory();

    AssertThrow(!materials.law->uses_sheet() ||
                  fibres.sheet_source != "automatic",
                ExcMessage("Materials/Passive law = " + materials.law_name +
                           " uses the sheet direction s0, and Fibres/Sheet "
                           "source = automatic gives an arbitrary one: set "
                           "Fibres/Sheet source = ellipsoid transmural, "
                           "prolate helix or file."));
    AssertThrow(!has_pressure_field(materials.incompressibility) ||
                  finite_element.degree >= 2,
                ExcMessage("Materials/Incompressibility = " +
                           std::string(materials.incompressibility ==
                                           Incompressibility::exact ?
                                         "exact" :
                                         "mixed penalty") +
                           " needs Finite "
                           "element/Polynomial degree = 2 (Taylor-Hood Q2/Q1 "
                           "or P2/P1); degree 1 would lock or be unstable."));
  }

  namespace
  {
    // The entries of `entries` that differ from `defaults` as a .prm file:
    // the keys "A/B/Entry" in order, so that the entries of a subsection
    // are contiguous.
    std::string
    prm_text(const std::map<std::string, std::string> &entries,
             const std::map<std::string, std::string> &defaults)
    {
      std::ostringstream       out;
      std::vector<std::string> open; // the subsections entered
      for (const auto &[key, value] : entries)
        {
          const auto d = defaults.find(key);
          if (d != defaults.end() && d->second == value)
            continue;
          std::vector<std::string> path =
            Utilities::split_string_list(key, '/');
          const std::string name = path.back();
          path.pop_back();
          std::size_t common = 0;
          while (common < open.size() && common < path.size() &&
                 open[common] == path[common])
            ++common;
          while (open.size() > common)
            {
              open.pop_back();
              out << std::string(2 * open.size(), ' ') << "end\n";
            }
          for (std::size_t i = common; i < path.size(); ++i)
            {
              out << std::string(2 * open.size(), ' ') << "subsection "
                  << path[i] << "\n";
              open.push_back(path[i]);
            }
          out << std::string(2 * open.size(), ' ') << "set " << name << " = "
              << value << "\n";
        }
      while (!open.empty())
        {
          open.pop_back();
          out << std::string(2 * open.size(), ' ') << "end\n";
        }
      return out.str();
    }

    // "Subsection/Entry" -> value of every entry of `prm`, from its short
    // listing ("subsection S", "set E = V", "end").
    std::map<std::string, std::string>
    entry_values(const ParameterHandler &prm)
    {
      std::ostringstream listing;
      prm.print_parameters(listing, ParameterHandler::ShortPRM);
      std::map<std::string, std::string> result;
      std::vector<std::string>           path;
      std::istringstream                 lines(listing.str());
      for (std::string line; std::getline(lines, line);)
        {
          line = Utilities::trim(line);
          if (line.rfind("subsection ", 0) == 0)
            path.push_back(Utilities::trim(line.substr(11)));
          else if (line == "end" && !path.empty())
            path.pop_back();
          else if (line.rfind("set ", 0) == 0)
            {
              const auto        equal = line.find('=');
              const std::string name =
                Utilities::trim(line.substr(4, equal - 4));
              std::string key;
              for (const std::string &section : path)
                key += section + "/";
              result[key + name] = equal == std::string::npos ?
                                     "" :
                                     Utilities::trim(line.substr(equal + 1));
            }
        }
      return result;
    }
  } // namespace

  std::vector<std::pair<std::string, std::string>>
  Scene::data_files() const
  {
    const bool mesh_file = mesh.type == "file" || mesh.type == "gmsh";
    const std::vector<std::pair<std::string, std::string>> all = {
      {"the mesh file (Mesh/File name)", mesh_file ? mesh.file_name : ""},
      {"the fibre file (Fibres/File name)", fibres.file},
      {"the sheet file (Fibres/Sheet file name)", fibres.sheet_file},
      {"the file of Activation/Depolarization time file",
       activation.depolarization_time_file},
      {"the file of Activation/Action potential duration file",
       activation.action_potential_duration_file},
      {"the pressure time series (Boundary conditions/Pressure file)",
       boundary_conditions.pressure_source ==
           BoundaryConditionParameters::PressureSource::time_series ?
         boundary_conditions.pressure_file :
         ""}};
    std::vector<std::pair<std::string, std::string>> files;
    for (const auto &[what, path] : all)
      if (!path.empty())
        files.emplace_back(what, path);
    return files;
  }

  void
  Scene::read(const std::string              &file,
              const std::vector<std::string> &overrides)
  {
    AssertThrow(!file.empty(), ExcMessage("The scene file name is empty."));
    {
      // An ifstream opens a directory without complaint and reads nothing
      // from it: ask the file system first.
      std::error_code code;
      AssertThrow(!std::filesystem::is_directory(file, code),
                  ExcMessage("The scene file " + file +
                             " is a directory, not a .prm file."));
      std::ifstream in(file);
      AssertThrow(in.good(),
                  ExcMessage("Cannot open the scene file " + file + "."));
    }
    directory = std::filesystem::absolute(file).parent_path().string();

    ParameterHandler prm;
    declare_parameters(prm);
    defaults = entry_values(prm);
    try
      {
        prm.parse_input(file,
                        "",
                        /*skip_undefined=*/false,
                        /*assert_mandatory_entries_are_found=*/false);
      }
    catch (const ExceptionBase &exc)
      {
        // "Line <N> of file <F>: No entry with name <E> was declared ...":
        // name the subsection and what was meant.
        std::string message = error_message(exc);
        std::smatch unknown;
        if (std::regex_search(message,
                              unknown,
                              std::regex("Line <([0-9]+)> of file <([^>]*)>: "
                                         "No entry with name <([^>]*)>")))
          message +=
            " " + unknown_entry_hint(defaults,
                                     subsection_at_line(unknown[2],
                                                        std::stoul(unknown[1])),
                                     unknown[3]);
        AssertThrow(false, ExcMessage(message));
      }

    for (const std::string &item : overrides)
      {
        const auto equal = item.find('=');
        AssertThrow(equal != std::string::npos,
                    ExcMessage(
                      "--set '" + item +
                      "' is not of the form 'Subsection/Entry=value'."));
        const std::string path  = Utilities::trim(item.substr(0, equal));
        const std::string value = Utilities::trim(item.substr(equal + 1));
        // Split by hand: split_string_list drops a trailing empty part, so
        // that 'Mesh/' would silently become the entry 'Mesh'.
        std::vector<std::string> parts;
        for (std::size_t begin = 0;;)
          {
            const auto slash = path.find('/', begin);
            parts.push_back(Utilities::trim(path.substr(begin, slash - begin)));
            if (slash == std::string::npos)
              break;
            begin = slash + 1;
          }
        AssertThrow(!path.empty(),
                    ExcMessage("--set '" + item +
                               "' names no entry: it must be of the form "
                               "'Subsection/Entry=value'."));
        for (const std::string &part : parts)
          AssertThrow(!part.empty(),
                      ExcMessage("--set '" + item + "': '" + path +
                                 "' has an empty subsection or entry name; "
                                 "it must be of the form "
                                 "'Subsection/Entry=value'."));
        // enter_subsection() would create an unknown subsection: name it.
        for (unsigned int i = 0; i + 1 < parts.size(); ++i)
          AssertThrow(
            prm.subsection_path_exists({parts.begin(), parts.begin() + i + 1}),
            ExcMessage("--set '" + item + "': there is no subsection '" +
                       parameter_path(parts, i + 1) +
                       "' (sarcomere --print-parameters lists them)."));
        try
          {
            for (unsigned int i = 0; i + 1 < parts.size(); ++i)
              prm.enter_subsection(parts[i]);
            prm.set(parts.back(), value);
            for (unsigned int i = 0; i + 1 < parts.size(); ++i)
              prm.leave_subsection();
          }
        catch (const ExceptionBase &exc)
          {
            // An entry that exists had a bad value: no hint.
            const std::string hint =
              defaults.count(parameter_path(parts, parts.size())) == 0 ?
                " " +
                  unknown_entry_hint(defaults,
                                     parameter_path(parts, parts.size() - 1),
                                     parts.back()) :
                "";
            AssertThrow(false,
                        ExcMessage("--set '" + item +
                                   "': " + error_message(exc) + hint));
          }
      }
    try
      {
        parse_parameters(prm);
      }
    catch (const ExceptionBase &exc)
      {
        AssertThrow(false,
                    ExcMessage("In the scene " + file + ": " +
                               error_message(exc)));
      }
    entries         = entry_values(prm);
    parameters_used = "# The scene " + file + " as sarcomere " +
                      SARCOMERE_VERSION +
                      " read it, the overrides applied: every entry that "
                      "differs from its default\n# (the others: sarcomere "
                      "--print-parameters). Relative file names are "
                      "relative to the folder of that scene.\n" +
                      prm_text(entries, defaults);
  }

} // namespace sarcomere
