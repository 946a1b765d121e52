#include <deal.II/base/exceptions.h>

#include <deal.II/base/function_parser.h>

#include <sarcomere/activation/activation.h>
#include <sarcomere/io/mesh_field.h>
#include <sarcomere/utilities/input.h>

#include <fstream>
#include <sstream>

namespace sarcomere
{
  namespace
  {
    const NamedChoice<DepolarizationSource> depolarization_source_choice(
      {{"expression", DepolarizationSource::expression},
       {"file", DepolarizationSource::file},
       {"eikonal", DepolarizationSource::eikonal}});
  } // namespace

  void
  ActivationParameters::declare_parameters(ParameterHandler &prm)
  {
    prm.enter_subsection("Activation");
    {
      prm.declare_entry(
        "Depolarization time source",
        "expression",
        Patterns::Selection(depolarization_source_choice.pattern()),
        "Where Td comes from: the Depolarization time expression, the "
        "Depolarization time file, or the arrival of a front from the "
        "stimulus of the subsection Eikonal. A non-empty file with source "
        "expression selects the file (as before this entry existed).");
      prm.declare_entry("Depolarization time",
                        "0",
                        Patterns::Anything(),
                        "Td(x, y, z), the seed's 'depol', e.g. 'x / 0.5' for a "
                        "wave at 0.5 m/s; evaluated at the mesh vertices and "
                        "interpolated [s].");
      prm.declare_entry("Depolarization time file",
                        "",
                        Patterns::Anything(),
                        "Td per mesh vertex from this file, relative to the "
                        "scene's folder: a text file with one number per "
                        "vertex in vertex order, or a .vtu or .xdmf file with "
                        "the point data Depolarization time array name "
                        "(doc/inputs.md); for Depolarization time source = "
                        "file (or expression, see there).");
      prm.declare_entry("Depolarization time array name",
                        "depolarization_time",
                        Patterns::Anything(),
                        "The point-data array of a .vtu or .xdmf "
                        "Depolarization time file that holds Td [s].");
      prm.declare_entry("Action potential duration",
                        "0.3",
                        Patterns::Anything(),
                        "APD(x, y, z), the seed's 'apd' [s].");
      prm.declare_entry("Action potential duration file",
                        "",
                        Patterns::Anything(),
                        "If not empty, APD per mesh vertex from this text, "
                        ".vtu or .xdmf file, as for the depolarization time.");
      prm.declare_entry("Action potential duration array name",
                        "action_potential_duration",
                        Patterns::Anything(),
                        "The point-data array of a .vtu or .xdmf Action "
                        "potential duration file that holds APD [s].");
      prm.declare_entry("Heart period",
                        "0.85",
                        Patterns::Double(0, Patterns::Double::max_double_value),
                        "The seed's 'heart_period' hp: activation repeats "
                        "every hp [s].");
      prm.declare_entry("Interpolation",
                        "quadrature points",
                        Patterns::Selection("quadrature points|cell centre"),
                        "Td and APD at each quadrature point from the linear "
                        "interpolation of the vertex values, or the average "
                        "of the cell's vertex values (the seed's choice).");
      EikonalParameters::declare_parameters(prm);
    }
    prm.leave_subsection();
  }

  void
  ActivationParameters::parse_parameters(ParameterHandler  &prm,
                                         const std::string &scene_directory)
  {
    prm.enter_subsection("Activation");
    depolarization_time       = prm.get("Depolarization time");
    action_potential_duration = prm.get("Action potential duration");
    const auto file           = [&](const std::string &entry) {
      const std::string name = prm.get(entry);
      return name.empty() ? name : resolve_path(scene_directory, name);
    };
    depolarization_time_file       = file("Depolarization time file");
    action_potential_duration_file = file("Action potential duration file");
    depolarization_time_array      = prm.get("Depolarization time array name");
    action_potential_duration_array =
      prm.get("Action potential duration array name");
    heart_period = prm.get_double("Heart period");
    cell_centre  = prm.get("Interpolation") == "cell centre";
    depolarization_source =
      depolarization_source_choice(prm.get("Depolarization time source"),
                                   "Activation/Depolarization time source");
    eikonal.parse_parameters(prm);
    prm.leave_subsection();
    AssertThrow(heart_period > 0,
                ExcMessage("Activation/Heart period must be > 0."));

    if (depolarization_source == DepolarizationSource::expression &&
        !depolarization_time_file.empty())
      depolarization_source = DepolarizationSource::file;
    AssertThrow(depolarization_source != DepolarizationSource::file ||
                  !depolarization_time_file.empty(),
                ExcMessage("Activation/Depolarization time source = file "
                           "needs Activation/Depolarization time file."));
    AssertThrow(depolarization_source != DepolarizationSource::eikonal ||
                  depolarization_time_file.empty(),
                ExcMessage("Activation/Depolarization time source = eikonal, "
                           "but Activation/Depolarization time file is set "
                           "too: empty it, or choose source = file."));
    if (depolarization_source == DepolarizationSource::eikonal)
      eikonal.check();
  }

  std::vector<double>
  vertex_field(const Triangulation<3> &triangulation,
               const std::string      &expression,
               const std::string      &file,
               const std::string      &array,
               const unsigned int      values_per_vertex,
               const std::string      &entry)
  {
    const unsigned int n_vertices = triangulation.n_vertices();
    if (is_field_file(file))
      return read_mesh_field(file,
                             entry + " file",
                             array,
                             entry + " array name",
                             values_per_vertex,
                             triangulation,
                             /*cell_data_allowed=*/false)
        .values;
    if (!file.empty())
      {
        std::vector<double> values = read_numbers(file, entry + " file");
        AssertThrow(values.size() == values_per_vertex * n_vertices,
                    ExcMessage(entry + " file " + file + " holds " +
                               std::to_string(values.size()) +
                               " numbers, but the mesh has " +
                               std::to_string(n_vertices) + " vertices (" +
                               std::to_string(values_per_vertex) +
                               " numbers per vertex expected). Vertex files "
                               "refer to the mesh before Mesh/Global "
                               "refinements, which must then be 0."));
        return values;
      }
    const auto function =
      make_function_parser<3>(expression, values_per_vertex, "x,y,z", entry);
    check_finite(*function, vertex_points(triangulation), {}, entry);
    std::vector<double> values(values_per_vertex * n_vertices);
    const auto         &vertices = triangulation.get_vertices();
    for (unsigned int v = 0; v < n_vertices; ++v)
      for (unsigned int c = 0; c < values_per_vertex; ++c)
        values[values_per_vertex * v + c] = function->value(vertices[v], c);
    return values;
  }

  std::vector<double>
  depolarization_times(const Triangulation<3>     &triangulation,
                       const ActivationParameters &parameters)
  {
    const std::string entry = "Activation/Depolarization time";
    if (parameters.depolarization_source == DepolarizationSource::expression)
      return vertex_field(
        triangulation, parameters.depolarization_time, "", "", 1, entry);
    if (parameters.depolarization_source == DepolarizationSource::file)
      return vertex_field(triangulation,
                          "",
                          parameters.depolarization_time_file,
                          parameters.depolarization_time_array,
                          1,
                          entry);
    return eikonal_depolarization_times(triangulation, parameters.eikonal);
  }

  std::vector<double>
  action_potential_durations(const Triangulation<3>     &triangulation,
                             const ActivationParameters &parameters)
  {
    return vertex_field(triangulation,
                        parameters.action_potential_duration,
                        parameters.action_potential_duration_file,
                        parameters.action_potential_duration_array,
                        1,
                        "Activation/Action potential duration");
  }
} // namespace sarcomere
