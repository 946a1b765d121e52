// The boundary terms of the residual (doc/equations.md, section 4), each an
// object the assembler loops over (as ASPECT's assembler lists): the
// follower pressure of Boundary conditions/Pressure (eq. 4.1), the
// spring-dashpot supports (eq. 4.4) and the cavities' pressures (eqs.
// 4.5-4.7). A new boundary term is one class here and one line in
// make_boundary_terms().
#ifndef sarcomere_solver_boundary_terms_h
#define sarcomere_solver_boundary_terms_h

#include <deal.II/fe/fe_values.h>
#include <deal.II/lac/full_matrix.h>
#include <deal.II/lac/vector.h>

#include <sarcomere/scene.h>
#include <sarcomere/solver/step_info.h>

#include <memory>
#include <vector>

namespace sarcomere
{
  // What a term sees of one boundary face of a cell: the face values, u,
  // grad u and the velocity v of the time scheme at its quadrature points,
  // dv/du, the component of each shape function, the shape functions of the
  // displacement (all, and those with support on the face) and the step.
  struct FaceData
  {
    const FEFaceValues<3>           &fe_face_values;
    const std::vector<Tensor<1, 3>> &u;
    const std::vector<Tensor<2, 3>> &grad_u;
    const std::vector<Tensor<1, 3>> &v;
    const double                     dv_du;
    const std::vector<unsigned int> &component;
    const std::vector<unsigned int> &dofs;
    const std::vector<unsigned int> &face_dofs;
    const StepInfo                  &step;
    const bool                       tangent;
  };

  // What the terms of one cell add: to the residual and the tangent, and
  // per cavity its volume and dV/du.
  struct CellTerms
  {
    Vector<double>              residual;
    FullMatrix<double>          matrix;
    std::vector<double>         cavity_volumes;
    std::vector<Vector<double>> cavity_gradients;
  };

  class BoundaryTerm
  {
  public:
    virtual ~BoundaryTerm() = default;

    virtual bool
    acts_on(const types::boundary_id id) const = 0;

    virtual void
    add(const FaceData &face, CellTerms &cell) const = 0;
  };

  // The terms of `scene`. The cavity terms read the cavity pressures from
  // `cavity_pressures` (one per cavity, owned by the caller) at each
  // assembly; without a coupling the cavities add no term.
  std::vector<std::unique_ptr<BoundaryTerm>>
  make_boundary_terms(const Scene               &scene,
                      const std::vector<double> &cavity_pressures);
} // namespace sarcomere

#endif
