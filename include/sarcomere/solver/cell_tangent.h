// The part of a cell's Jacobian that each quadrature point adds (eq. 1.3),
// for the shape functions N_i of component c_i with gradients g_i:
//   K_ij += (g_i . A[c_i] . g_j[c_j]) JxW                (displacements)
//   K_ij += (dP/dp[c_i] : g_i) N_j JxW, and its transpose  (u-p, mixed)
//   K_ij += d(constraint)/dp N_i N_j JxW                  (p-p, mixed)
// The displacement block is a sum over the points q and the directions L,
//   K_(i),(J,c) = sum_qL T_c[i][qL] G[qL][J],  T_c[i][qL] = (g_i . A[c_i]
//   JxW)[c][L],  G[qL][J] = dN_J/dX_L(q),
// with J the scalar shape functions: add() fills the columns of point q,
// finish() forms the three products (BLAS) once per cell.
#ifndef sarcomere_solver_cell_tangent_h
#define sarcomere_solver_cell_tangent_h

#include <deal.II/base/tensor.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/lac/full_matrix.h>

#include <sarcomere/materials/stress_response.h>

#include <array>
#include <vector>

namespace sarcomere
{
  using namespace dealii;

  class CellTangent
  {
  public:
    explicit CellTangent(const FiniteElement<3> &fe);

    // Adds the point q with its stress response and weight JxW (the
    // displacement block is only recorded, see finish()).
    void
    add(const FEValues<3>    &fe_values,
        const unsigned int    q,
        const StressResponse &response,
        const double          JxW,
        FullMatrix<double>   &matrix);

    // Adds the displacement block of the points recorded by add().
    void
    finish(FullMatrix<double> &matrix);

    // The vector component of each shape function of the cell.
    const std::vector<unsigned int> &
    components() const
    {
      return component;
    }

    // The shape functions of the displacement, of all the cell and of
    // those with support on its face f.
    const std::vector<unsigned int> &
    displacement_dofs() const
    {
      return displacements;
    }
    const std::vector<unsigned int> &
    face_displacement_dofs(const unsigned int f) const
    {
      return face_displacements[f];
    }

  private:
    std::vector<unsigned int> component;     // of each shape function
    std::vector<unsigned int> displacements; // the shape functions of u
    std::vector<unsigned int> pressures;     // and of p (mixed)
    std::vector<std::vector<unsigned int>> face_displacements; // per face
    std::vector<std::vector<unsigned int>> dof_of;  // [c][J]: the i of (J, c)
    std::array<FullMatrix<double>, 3>      T;       // T_c[i][qL], i over u only
    FullMatrix<double>                     G;       // G[qL][J]
    FullMatrix<double>                     product; // T_c G
  };
} // namespace sarcomere

#endif
