// The discretisation of a scene: mesh, finite element (Taylor-Hood or
// displacement only, hexahedra or tetrahedra), mapping, quadrature, DoFs
// numbered block by block (displacement, then pressure), their partition
// over the MPI ranks, Dirichlet constraints and the block sparsity pattern
// of the Jacobian.
#ifndef sarcomere_solver_discretisation_h
#define sarcomere_solver_discretisation_h

#include <deal.II/base/function.h>
#include <deal.II/base/index_set.h>
#include <deal.II/base/mpi.h>
#include <deal.II/base/quadrature.h>
#include <deal.II/distributed/shared_tria.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/fe/fe_system.h>
#include <deal.II/fe/mapping.h>
#include <deal.II/grid/filtered_iterator.h>
#include <deal.II/lac/affine_constraints.h>
#include <deal.II/lac/block_sparsity_pattern.h>
#include <deal.II/lac/trilinos_sparsity_pattern.h>

#include <sarcomere/scene.h>
#include <sarcomere/solver/linear_algebra.h>
#include <sarcomere/utilities/space_time_function.h>

#include <memory>
#include <string>

namespace sarcomere
{
  using namespace dealii;

  // The components of the finite element (as in step-44): the displacement
  // u_x, u_y, u_z from first_u_component, then, with the mixed
  // formulation, the pressure at p_component.
  constexpr unsigned int first_u_component = 0;
  constexpr unsigned int p_component       = 3;
  constexpr bool
  is_displacement(const unsigned int component)
  {
    return component < p_component;
  }

  class Discretisation
  {
  public:
    explicit Discretisation(const Scene &scene);
    ~Discretisation();

    // Builds the mesh (checking the boundary ids the scene names), the
    // element, the DoFs, the homogeneous constraints and the sparsity.
    void
    setup();

    // A vector with the block partition of the DoFs: owned entries only, or
    // with the ghost entries of the locally owned cells.
    void
    reinit_owned(VectorType &v) const;
    void
    reinit_ghosted(VectorType &v) const;

    // Locally owned cells only (every rank holds the whole mesh).
    auto
    owned_cells() const
    {
      return filter_iterators(dof_handler.active_cell_iterators(),
                              IteratorFilters::LocallyOwnedCell());
    }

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

    MPI_Comm                               mpi_communicator;
    parallel::shared::Triangulation<3>     triangulation;
    std::unique_ptr<Mapping<3>>            mapping;
    std::unique_ptr<FESystem<3>>           fe;
    std::unique_ptr<FiniteElement<3>>      linear_fe; // Q1 or P1: vertex fields
    DoFHandler<3>                          dof_handler;
    Quadrature<3>                          quadrature;
    Quadrature<2>                          face_quadrature;
    std::vector<types::global_dof_index>   dofs_per_block;
    std::vector<IndexSet>                  owned_partitioning;    // per block
    std::vector<IndexSet>                  relevant_partitioning; // per block
    IndexSet                               owned_dofs, relevant_dofs;
    AffineConstraints<double>              zero_constraints; // on relevant DoFs
    TrilinosWrappers::BlockSparsityPattern sparsity_pattern;

  private:
    void
    make_finite_element();
    void
    add_dirichlet_constraints(const Function<3>         &values,
                              AffineConstraints<double> &constraints) const;

    const Scene                       &scene;
    const bool                         mixed_;
    std::string                        description_;
    std::unique_ptr<SpaceTimeFunction> dirichlet_displacement;
  };
} // namespace sarcomere

#endif
