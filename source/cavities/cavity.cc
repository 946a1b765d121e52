#include <deal.II/base/utilities.h>

#include <sarcomere/boundary_conditions/boundary_conditions.h>
#include <sarcomere/cavities/cavity.h>

#include <array>
#include <cmath>
#include <map>

namespace sarcomere
{
  void
  declare_cavity_parameters(ParameterHandler &prm)
  {
    prm.enter_subsection("Cavities");
    prm.declare_entry("Boundary ids",
                      "",
                      Patterns::Anything(),
                      "The cavities, each with the boundary ids of its wall "
                      "(the endocardium), e.g. 'lv: 1' or 'lv: 1; rv: 2, 3'. "
                      "The name is the prefix of its statistics.csv columns "
                      "(lv_volume, lv_pressure, ...). Each cavity's volume "
                      "is closed by the plane through its base point.");
    prm.declare_entry("Base points",
                      "",
                      Patterns::Anything(),
                      "A point on the plane that closes each cavity (the "
                      "base plane, which must stay planar: a fixed base), "
                      "by name, e.g. 'lv: 0, 0, 0.01'; a cavity not named "
                      "here is closed through the origin [length unit].");
    prm.leave_subsection();
  }

  namespace
  {
    // "name: a, b, c; name2: ..." as name -> the list after the colon.
    std::vector<std::pair<std::string, std::vector<std::string>>>
    keyed_lists(const std::string &text, const std::string &entry)
    {
      std::vector<std::pair<std::string, std::vector<std::string>>> items;
      for (const std::string &item : Utilities::split_string_list(text, ';'))
        {
          const auto colon = item.find(':');
          AssertThrow(colon != std::string::npos,
                      ExcMessage("Cavities/" + entry + ": '" + item +
                                 "' is not of the form 'name: values'."));
          const std::string name = Utilities::trim(item.substr(0, colon));
          AssertThrow(!name.empty() &&
                        name.find_first_of(",\" \t") == std::string::npos,
                      ExcMessage("Cavities/" + entry + ": '" + item +
                                 "' needs a name without spaces, commas or "
                                 "quotes before the colon."));
          for (const auto &known : items)
            AssertThrow(known.first != name,
                        ExcMessage("Cavities/" + entry + ": the cavity '" +
                                   name + "' is named twice."));
          items.emplace_back(
            name, Utilities::split_string_list(item.substr(colon + 1), ','));
        }
      return items;
    }
  } // namespace

  std::vector<Cavity>
  parse_cavity_parameters(ParameterHandler &prm)
  {
    prm.enter_subsection("Cavities");
    const auto ids    = keyed_lists(prm.get("Boundary ids"), "Boundary ids");
    const auto points = keyed_lists(prm.get("Base points"), "Base points");
    prm.leave_subsection();
    std::vector<Cavity> cavities;
    for (const auto &[name, values] : ids)
      {
        Cavity cavity;
        cavity.name = name;
        for (const std::string &value : values)
          {
            int id = -1;
            try
              {
                id = Utilities::string_to_int(value);
              }
            catch (...)
              {}
            AssertThrow(id >= 0 && id <= 255,
                        ExcMessage("Cavities/Boundary ids: '" + value +
                                   "' of the cavity '" + name +
                                   "' is not a boundary id (0 to 255)."));
            cavity.boundary_ids.insert(id);
          }
        AssertThrow(!cavity.boundary_ids.empty(),
                    ExcMessage("Cavities/Boundary ids: the cavity '" + name +
                               "' has no boundary ids."));
        cavities.push_back(cavity);
      }
    for (const auto &[name, values] : points)
      {
        auto cavity =
          std::find_if(cavities.begin(), cavities.end(), [&](const Cavity &c) {
            return c.name == name;
          });
        AssertThrow(cavity != cavities.end(),
                    ExcMessage("Cavities/Base points: there is no cavity '" +
                               name + "' in Cavities/Boundary ids."));
        bool ok = values.size() == 3;
        for (unsigned int d = 0; ok && d < 3; ++d)
          try
            {
              cavity->base_point[d] = Utilities::string_to_double(values[d]);
              ok                    = std::isfinite(cavity->base_point[d]);
            }
          catch (...)
            {
              ok = false;
            }
        AssertThrow(ok,
                    ExcMessage("Cavities/Base points: the point of '" + name +
                               "' must be three finite numbers 'x, y, z'."));
      }
    return cavities;
  }

  double
  add_cavity_face(const FEFaceValuesBase<3>       &fe_face_values,
                  const std::vector<Tensor<1, 3>> &u,
                  const std::vector<Tensor<2, 3>> &grad_u,
                  const std::vector<unsigned int> &component,
                  const std::vector<unsigned int> &dofs,
                  const Point<3>                  &x0,
                  Vector<double>                  *gradient,
                  FullMatrix<double>              *hessian,
                  const double                     hessian_factor)
  {
    const bool with_hessian = hessian != nullptr && hessian_factor != 0;
    // Per point, of the shape functions of the displacement: their values,
    // gradients, grad N_i x N and DT[e_c (x) grad N_i] for c = 0, 1, 2.
    const std::size_t         n = dofs.size();
    std::vector<double>       N_i(with_hessian ? n : 0);
    std::vector<Tensor<1, 3>> grad_i(N_i.size()), grad_i_x_N(N_i.size()),
      DT_grad_i(N_i.size());
    double volume = 0;
    for (unsigned int q = 0; q < fe_face_values.n_quadrature_points; ++q)
      {
        const Tensor<2, 3>  F = unit_symmetric_tensor<3>() + grad_u[q];
        const Tensor<1, 3> &N = fe_face_values.normal_vector(q);
        // T = cof(F) N and dT_a/dF_kK: the follower load of a unit pressure.
        const FollowerPressureResponse T =
          follower_pressure(1., F, N, gradient || hessian);
        const Tensor<1, 3> x   = fe_face_values.quadrature_point(q) + u[q] - x0;
        const double       JxW = fe_face_values.JxW(q);
        volume -= x * T.traction * JxW / 3.;
        if (gradient)
          {
            // x . DT[e_c (x) grad N_i] = (sum_a x_a dT_a/dF_c.) . grad N_i
            std::array<Tensor<1, 3>, 3> x_dT;
            for (unsigned int c = 0; c < 3; ++c)
              for (unsigned int a = 0; a < 3; ++a)
                x_dT[c] += x[a] * T.dtraction_dF[a][c];
            for (const unsigned int i : dofs)
              {
                const unsigned int c_i = component[i];
                (*gradient)(i) -=
                  (T.traction[c_i] * fe_face_values.shape_value(i, q) +
                   x_dT[c_i] * fe_face_values.shape_grad(i, q)) *
                  JxW / 3.;
              }
          }
        if (!with_hessian)
          continue;
        for (std::size_t a = 0; a < n; ++a)
          {
            const unsigned int i = dofs[a];
            N_i[a]               = fe_face_values.shape_value(i, q);
            grad_i[a]            = fe_face_values.shape_grad(i, q);
            grad_i_x_N[a]        = cross_product_3d(grad_i[a], N);
            for (unsigned int c = 0; c < 3; ++c)
              DT_grad_i[a][c] = T.dtraction_dF[c][component[i]] * grad_i[a];
          }
        // d2V/du_i du_j is symmetric: the upper triangle, added to both.
        const double scale = -hessian_factor * JxW / 3.;
        for (std::size_t a = 0; a < n; ++a)
          {
            const unsigned int i   = dofs[a];
            const unsigned int c_i = component[i];
            for (std::size_t b = a; b < n; ++b)
              {
                const unsigned int j   = dofs[b];
                const unsigned int c_j = component[j];
                // x . (e_ci x e_cj) = epsilon_{k ci cj} x_k, and
                // N . (grad N_i x grad N_j) = grad N_i . (grad N_j x N)
                const double x_cross =
                  c_i == c_j ?
                    0. :
                    ((c_j == (c_i + 1) % 3) ? 1. : -1.) * x[3 - c_i - c_j];
                const double d2V =
                  (DT_grad_i[b][c_i] * N_i[a] + DT_grad_i[a][c_j] * N_i[b] +
                   x_cross * (grad_i[a] * grad_i_x_N[b])) *
                  scale;
                (*hessian)(i, j) += d2V;
                if (j != i)
                  (*hessian)(j, i) += d2V;
              }
          }
      }
    return volume;
  }
} // namespace sarcomere
