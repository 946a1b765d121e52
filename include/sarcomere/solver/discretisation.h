// The discretisation of a scene: mesh, finite element (Taylor-Hood or
// displacement only, hexahedra or tetrahedra), mapping, quadrature, DoFs,
// Dirichlet constraints and the sparsity pattern of the Jacobian.
#ifndef sarcomere_solver_discretisation_h
#define sarcomere_solver_discretisation_h

#include <deal.II/base/function.h>
#include <deal.II/base/function_parser.h>
#include <deal.II/base/quadrature.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/fe/fe_system.h>
#include <deal.II/fe/mapping.h>
#include <deal.II/grid/tria.h>
#include <deal.II/lac/affine_constraints.h>
#include <deal.II/lac/sparsity_pattern.h>

#include <sarcomere/scene.h>

#include <memory>
#include <string>

namespace sarcomere
{
  using namespace dealii;

  class Discretisation
  {
  public:
    explicit Discretisation(const Scene &scene);
    ~Discretisation();

    // Builds the mesh (checking the boundary ids the scene names), the
    // element, the DoFs, the homogeneous constraints and the sparsity.
    void
    setup();

    // The Dirichlet constraints with the values of Boundary conditions/
    // Dirichlet displacement at time t.
    AffineConstraints<double>
    dirichlet_constraints(const double t) const;

    // "Q2/Q1 hexahedra, ..." for the log.
    const std::string &
    description() const
    {
      return description_;
    }

    // Mixed displacement-pressure element (Incompressibility = exact).
    bool
    mixed() const
    {
      return mixed_;
    }

    Triangulation<3>                  triangulation;
    std::unique_ptr<Mapping<3>>       mapping;
    std::unique_ptr<FESystem<3>>      fe;
    std::unique_ptr<FiniteElement<3>> linear_fe; // Q1 or P1: vertex fields
    DoFHandler<3>                     dof_handler;
    Quadrature<3>                     quadrature;
    Quadrature<2>                     face_quadrature;
    AffineConstraints<double>         zero_constraints;
    SparsityPattern                   sparsity_pattern;

  private:
    void
    make_finite_element();
    void
    add_dirichlet_constraints(const Function<3>         &values,
                              AffineConstraints<double> &constraints) const;

    const Scene                       &scene;
    const bool                         mixed_;
    std::string                        description_;
    std::unique_ptr<FunctionParser<3>> dirichlet_displacement;
  };
} // namespace sarcomere

#endif
