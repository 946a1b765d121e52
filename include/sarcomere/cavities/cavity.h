// Cavities: the blood-filled volumes a scene couples to (doc/equations.md,
// eqs. 4.5-4.7 and 5.1). Each has a name (the prefix of its statistics
// columns), the boundary ids of its wall and a point on the plane that
// closes it. The one implementation of its volume V(u), with dV/du and
// d2V/du2, serves the assembly, the couplings and the postprocessing.
#ifndef sarcomere_cavities_cavity_h
#define sarcomere_cavities_cavity_h

#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/point.h>
#include <deal.II/base/tensor.h>
#include <deal.II/base/types.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/lac/full_matrix.h>
#include <deal.II/lac/vector.h>

#include <set>
#include <string>
#include <vector>

namespace sarcomere
{
  using namespace dealii;

  struct Cavity
  {
    std::string                  name;
    std::set<types::boundary_id> boundary_ids;
    Point<3>                     base_point; // on the closing plane
  };

  // The subsection `Cavities`: Boundary ids and Base points, keyed by name.
  void
  declare_cavity_parameters(ParameterHandler &prm);
  std::vector<Cavity>
  parse_cavity_parameters(ParameterHandler &prm);

  // One face's share of the volume enclosed by the cavity wall and the
  // closing plane through x0 (eq. 5.1; the plane adds nothing, since
  // (x - x0) . n = 0 on it):
  //   V = -1/3 int (x - x0) . T dA,   T = cof(F) N,  x = X + u,
  // and, if asked, its derivatives for the shape functions phi_i = N_i e_ci
  // of the displacement (`dofs`, those with component[i] < 3; the others
  // get 0):
  //   dV/du_i = -1/3 int [T . phi_i + (x - x0) . DT[grad phi_i]] dA,
  //   d2V/du_i du_j = -1/3 int [DT[grad phi_j] . phi_i + DT[grad phi_i] .
  //                   phi_j + (x - x0) . (e_ci x e_cj) N . (grad N_i x
  //                   grad N_j)] dA,
  // where the last term is D2T (cof(F) is quadratic in F). `u` and `grad_u`
  // are the displacement and its gradient at the face's quadrature points;
  // `gradient` gets dV/du_i added, `hessian` hessian_factor d2V/du_i du_j.
  double
  add_cavity_face(const FEFaceValuesBase<3>       &fe_face_values,
                  const std::vector<Tensor<1, 3>> &u,
                  const std::vector<Tensor<2, 3>> &grad_u,
                  const std::vector<unsigned int> &component,
                  const std::vector<unsigned int> &dofs,
                  const Point<3>                  &x0,
                  Vector<double>                  *gradient       = nullptr,
                  FullMatrix<double>              *hessian        = nullptr,
                  const double                     hessian_factor = 1.);
} // namespace sarcomere

#endif
