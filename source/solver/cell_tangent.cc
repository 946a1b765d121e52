#include <sarcomere/solver/cell_tangent.h>
#include <sarcomere/solver/discretisation.h>

namespace sarcomere
{
  CellTangent::CellTangent(const FiniteElement<3> &fe)
    : component(fe.n_dofs_per_cell())
    , face_displacements(fe.reference_cell().n_faces())
    // Base element 0 is the displacement's scalar element.
    , dof_of(3, std::vector<unsigned int>(fe.base_element(0).n_dofs_per_cell()))
  {
    for (unsigned int i = 0; i < fe.n_dofs_per_cell(); ++i)
      {
        const auto [c, J] = fe.system_to_component_index(i);
        component[i]      = c;
        (is_displacement(c) ? displacements : pressures).push_back(i);
        if (is_displacement(c))
          dof_of[c][J] = i;
      }
    for (unsigned int f = 0; f < face_displacements.size(); ++f)
      for (const unsigned int i : displacements)
        if (fe.has_support_on_face(i, f))
          face_displacements[f].push_back(i);
  }

  void
  CellTangent::add(const FEValues<3>    &fe_values,
                   const unsigned int    q,
                   const StressResponse &response,
                   const double          JxW,
                   FullMatrix<double>   &matrix)
  {
    const unsigned int n_u      = displacements.size();
    const unsigned int n_scalar = dof_of[0].size();
    const unsigned int n_q      = fe_values.n_quadrature_points;
    if (q == 0 && (G.m() != 3 * n_q || G.n() != n_scalar))
      {
        G.reinit(3 * n_q, n_scalar);
        for (auto &T_c : T)
          T_c.reinit(n_u, 3 * n_q);
        product.reinit(n_u, n_scalar);
      }
    for (unsigned int J = 0; J < n_scalar; ++J)
      {
        const Tensor<1, 3> &g = fe_values.shape_grad(dof_of[0][J], q);
        for (unsigned int L = 0; L < 3; ++L)
          G(3 * q + L, J) = g[L];
      }
    for (unsigned int a = 0; a < n_u; ++a)
      {
        const unsigned int  i  = displacements[a];
        const Tensor<1, 3> &g  = fe_values.shape_grad(i, q);
        const auto         &Ai = response.A[component[i]];
        for (unsigned int c = 0; c < 3; ++c)
          for (unsigned int L = 0; L < 3; ++L)
            T[c](a, 3 * q + L) =
              (g[0] * Ai[0][c][L] + g[1] * Ai[1][c][L] + g[2] * Ai[2][c][L]) *
              JxW;
      }
    for (const unsigned int j : pressures)
      {
        const double N_j = fe_values.shape_value(j, q);
        for (const unsigned int i : displacements)
          {
            const double coupling =
              (response.dP_dp[component[i]] * fe_values.shape_grad(i, q)) *
              N_j * JxW;
            matrix(i, j) += coupling;
            matrix(j, i) += coupling;
          }
        for (const unsigned int k : pressures)
          matrix(j, k) +=
            response.dconstraint_dp * N_j * fe_values.shape_value(k, q) * JxW;
      }
  }

  void
  CellTangent::finish(FullMatrix<double> &matrix)
  {
    for (unsigned int c = 0; c < 3; ++c)
      {
        T[c].mmult(product, G);
        for (unsigned int a = 0; a < displacements.size(); ++a)
          for (unsigned int J = 0; J < product.n(); ++J)
            matrix(displacements[a], dof_of[c][J]) += product(a, J);
      }
  }
} // namespace sarcomere
