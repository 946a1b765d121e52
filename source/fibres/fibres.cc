#include <deal.II/base/exceptions.h>

#include <sarcomere/activation/activation.h>
#include <sarcomere/fibres/fibres.h>
#include <sarcomere/utilities/input.h>

#include <algorithm>
#include <cmath>
#include <iomanip>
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
  FibreParameters::parse_parameters(ParameterHandler  &prm,
                                    const std::string &scene_directory)
  {
    prm.enter_subsection("Fibres");
    source    = prm.get("Source");
    direction = prm.get("Direction");
    file      = prm.get("File name");
    AssertThrow(source != "file" || !file.empty(),
                ExcMessage(
                  "Fibres/File name is required with Fibres/Source = file."));
    if (!file.empty())
      file = resolve_path(scene_directory, file);
    helix_endo = prm.get_double("Helix angle endocardium");
    helix_epi  = prm.get_double("Helix angle epicardium");
    per_cell   = prm.get("File data") == "per cell";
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
        expression = make_function_parser<3>(parameters.direction,
                                             3,
                                             "x,y,z",
                                             "Fibres/Direction");
        check_finite(*expression,
                     vertex_points(triangulation),
                     {},
                     "Fibres/Direction");
        return;
      }
    const std::vector<double> values =
      read_numbers(parameters.file, "Fibres/File name");
    const unsigned int n = parameters.per_cell ?
                             triangulation.n_active_cells() :
                             triangulation.n_vertices();
    AssertThrow(values.size() == 3 * n,
                ExcMessage("Fibres/File name " + parameters.file + " holds " +
                           std::to_string(values.size()) + " numbers, but " +
                           std::to_string(3 * n) + " are needed (3 per " +
                           (parameters.per_cell ? "cell" : "vertex") + ", " +
                           std::to_string(n) +
                           (parameters.per_cell ? " cells" : " vertices") +
                           ")."));
    // read_numbers() refuses numbers that are not finite.
    data.resize(n);
    for (unsigned int i = 0; i < n; ++i)
      for (unsigned int d = 0; d < 3; ++d)
        data[i][d] = values[3 * i + d];
    if (parameters.per_cell)
      for (unsigned int i = 0; i < n; ++i)
        AssertThrow(data[i].norm_square() > 0,
                    ExcMessage("The fibres of " + parameters.file +
                               " (Fibres/File name) have zero length in cell " +
                               std::to_string(i) + " (numbers " +
                               std::to_string(3 * i + 1) + " to " +
                               std::to_string(3 * i + 3) + " of the file)."));
  }

  namespace
  {
    // The largest absolute component of `f`.
    double
    max_component(const Tensor<1, 3> &f)
    {
      return std::max({std::abs(f[0]), std::abs(f[1]), std::abs(f[2])});
    }
  } // namespace

  void
  FibreField::at_quadrature_points(
    const typename Triangulation<3>::active_cell_iterator &cell,
    const FEValues<3>                                     &linear_values,
    std::vector<Tensor<1, 3>>                             &fibres) const
  {
    const unsigned int n_q = linear_values.n_quadrature_points;
    fibres.resize(n_q);
    const bool interpolated =
      parameters.source == "file" && !parameters.per_cell;
    // Per-vertex vectors are interpolated after division by the largest
    // component on the cell: the directions are the same, and neither the
    // sum nor the norm below can overflow. A length below 1e-12 of that
    // scale is then a cancellation, not a direction.
    double vertex_scale = 1;
    if (interpolated)
      {
        vertex_scale = 0;
        for (const unsigned int v : cell->vertex_indices())
          vertex_scale =
            std::max(vertex_scale, max_component(data[cell->vertex_index(v)]));
      }
    const auto where = [&](const unsigned int q) {
      std::ostringstream point;
      point << std::setprecision(6) << linear_values.quadrature_point(q);
      return "The fibre of " +
             (parameters.source == "file" ?
                parameters.file + " (Fibres/File name)" :
                "Fibres/" + std::string(expression ?
                                          "Direction" :
                                          "Source = " + parameters.source)) +
             " at the point (" + point.str() + ")";
    };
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
        else if (vertex_scale > 0)
          for (const unsigned int v : cell->vertex_indices())
            f += linear_values.shape_value(v, q) *
                 (data[cell->vertex_index(v)] / vertex_scale);
        // Normalise in two steps, by the largest component first, so that
        // large finite vectors (1e300) do not overflow to an infinite norm.
        const double scale = max_component(f);
        AssertThrow(std::isfinite(scale),
                    ExcMessage(where(q) + " is not finite: (" + [&] {
                      std::ostringstream out;
                      out << f;
                      return out.str();
                    }() + ")."));
        AssertThrow(scale > (interpolated ? 1e-12 : 0.),
                    ExcMessage(where(q) + " has zero length."));
        const Tensor<1, 3> g = f / scale;
        fibres[q]            = g / g.norm();
      }
  }
} // namespace sarcomere
