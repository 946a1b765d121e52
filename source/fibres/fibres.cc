#include <deal.II/base/exceptions.h>

#include <sarcomere/activation/activation.h>
#include <sarcomere/fibres/fibres.h>
#include <sarcomere/utilities/input.h>

#include <sstream>

namespace sarcomere
{
  void
  FibreParameters::declare_parameters(ParameterHandler &prm)
  {
    prm.enter_subsection("Fibres");
    {
      prm.declare_entry("Source",
                        "expression",
                        Patterns::Selection("expression|file|ellipsoid helix"),
                        "Where the fibres come from: the Direction expression; "
                        "the File name; or the rule of Land et al. 2015 on the "
                        "truncated ellipsoid of the Mesh subsection, helix "
                        "angle alpha = alpha_endo + (alpha_epi - alpha_endo) t "
                        "in the transmural coordinate t (doc/geometry.md).");
      prm.declare_entry("Helix angle endocardium",
                        "90",
                        Patterns::Double(-180, 180),
                        "alpha at t = 0 for Source = ellipsoid helix "
                        "[degrees].");
      prm.declare_entry("Helix angle epicardium",
                        "-90",
                        Patterns::Double(-180, 180),
                        "alpha at t = 1 for Source = ellipsoid helix "
                        "[degrees].");
      prm.declare_entry("Direction",
                        "1; 0; 0",
                        Patterns::Anything(),
                        "Fibre direction f0(x, y, z) in the reference "
                        "configuration, three expressions separated by ';'; "
                        "normalised at every point [-].");
      prm.declare_entry("File name",
                        "",
                        Patterns::Anything(),
                        "For Source = file: a text file with three numbers "
                        "per vertex or per cell, in mesh order, relative to "
                        "the scene's folder.");
      prm.declare_entry("File data",
                        "per vertex",
                        Patterns::Selection("per vertex|per cell"),
                        "What the fibre file holds: vectors per mesh vertex "
                        "(interpolated to the quadrature points, then "
                        "normalised) or per cell.");
    }
    prm.leave_subsection();
  }

  void
  FibreParameters::parse_parameters(ParameterHandler &prm, const std::string &scene_directory)
  {
    prm.enter_subsection("Fibres");
    source    = prm.get("Source");
    direction = prm.get("Direction");
    file      = prm.get("File name");
    AssertThrow(source != "file" || !file.empty(),
                ExcMessage("Fibres/File name is required with Fibres/Source = file."));
    if (!file.empty())
      file = resolve_path(scene_directory, file);
    helix_endo = prm.get_double("Helix angle endocardium");
    helix_epi  = prm.get_double("Helix angle epicardium");
    per_cell = prm.get("File data") == "per cell";
    prm.leave_subsection();
  }

  FibreField::FibreField(const FibreParameters    &parameters,
                         const Triangulation<3>   &triangulation,
                         const TruncatedEllipsoid &ellipsoid)
    : parameters(parameters)
    , ellipsoid(ellipsoid)
  {
    if (parameters.source == "ellipsoid helix")
      return;
    if (parameters.source == "expression")
      {
        expression = make_function_parser<3>(parameters.direction, 3, "x,y,z", "Fibres/Direction");
        return;
      }
    const std::vector<double> values = read_numbers(parameters.file, "Fibres/File name");
    const unsigned int        n =
      parameters.per_cell ? triangulation.n_active_cells() : triangulation.n_vertices();
    AssertThrow(values.size() == 3 * n,
                ExcMessage("Fibres/File name " + parameters.file + " holds " +
                           std::to_string(values.size()) + " numbers, but " +
                           std::to_string(3 * n) + " are needed (3 per " +
                           (parameters.per_cell ? "cell" : "vertex") + ", " +
                           std::to_string(n) + (parameters.per_cell ? " cells" : " vertices") +
                           ")."));
    data.resize(n);
    for (unsigned int i = 0; i < n; ++i)
      for (unsigned int d = 0; d < 3; ++d)
        data[i][d] = values[3 * i + d];
  }

  void
  FibreField::at_quadrature_points(const typename Triangulation<3>::active_cell_iterator &cell,
                                   const FEValues<3>         &linear_values,
                                   std::vector<Tensor<1, 3>> &fibres) const
  {
    const unsigned int n_q = linear_values.n_quadrature_points;
    fibres.resize(n_q);
    for (unsigned int q = 0; q < n_q; ++q)
      {
        Tensor<1, 3> f;
        if (parameters.source == "ellipsoid helix")
          f = helix_fibre_direction(linear_values.quadrature_point(q),
                                    ellipsoid,
                                    parameters.helix_endo,
                                    parameters.helix_epi);
        else if (expression)
          for (unsigned int d = 0; d < 3; ++d)
            f[d] = expression->value(linear_values.quadrature_point(q), d);
        else if (parameters.per_cell)
          f = data[cell->active_cell_index()];
        else
          for (const unsigned int v : cell->vertex_indices())
            f += linear_values.shape_value(v, q) * data[cell->vertex_index(v)];
        const double norm = f.norm();
        if (!(norm > 1e-12))
          {
            std::ostringstream where;
            where << linear_values.quadrature_point(q);
            AssertThrow(false,
                        ExcMessage((parameters.source == "file" ?
                                      "The fibres of " + parameters.file :
                                      "Fibres/" + std::string(expression ? "Direction" : "Source")) +
                                   " have zero length at the point (" + where.str() + ")."));
          }
        fibres[q] = f / norm;
      }
  }
} // namespace sarcomere
