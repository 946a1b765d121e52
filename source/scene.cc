#include <deal.II/base/exceptions.h>
#include <deal.II/base/utilities.h>

#include <sarcomere/scene.h>

#include <filesystem>
#include <fstream>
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
    TimeParameters::declare_parameters(prm);
    nonlinear_solver.declare_parameters(prm);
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
    boundary_conditions.parse_parameters(prm);
    time.parse_parameters(prm);
    nonlinear_solver.parse_parameters(prm);
    output.parse_parameters(prm);

    AssertThrow(materials.incompressibility != Incompressibility::exact ||
                  finite_element.degree >= 2,
                ExcMessage("Materials/Incompressibility = exact needs Finite "
                           "element/Polynomial degree = 2 (Taylor-Hood Q2/Q1 "
                           "or P2/P1); degree 1 would lock or be unstable."));
  }

  void
  Scene::read(const std::string &file, const std::vector<std::string> &overrides)
  {
    {
      std::ifstream in(file);
      AssertThrow(in.good(),
                  ExcMessage("Cannot open the scene file " + file + "."));
    }
    directory = std::filesystem::absolute(file).parent_path().string();

    ParameterHandler prm;
    declare_parameters(prm);
    try
      {
        prm.parse_input(file, "", /*skip_undefined=*/false,
                        /*assert_mandatory_entries_are_found=*/false);
      }
    catch (const ExceptionBase &exc)
      {
        AssertThrow(false, ExcMessage(error_message(exc)));
      }

    for (const std::string &item : overrides)
      {
        const auto equal = item.find('=');
        AssertThrow(equal != std::string::npos,
                    ExcMessage("--set '" + item +
                               "' is not of the form 'Subsection/Entry=value'."));
        const std::string path  = Utilities::trim(item.substr(0, equal));
        const std::string value = Utilities::trim(item.substr(equal + 1));
        const auto        parts = Utilities::split_string_list(path, '/');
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
            AssertThrow(false,
                        ExcMessage("--set '" + item + "': " +
                                   error_message(exc)));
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
  }

} // namespace sarcomere
