#include <deal.II/base/quadrature_lib.h>
#include <deal.II/dofs/dof_renumbering.h>
#include <deal.II/dofs/dof_tools.h>
#include <deal.II/fe/fe_q.h>
#include <deal.II/fe/fe_simplex_p.h>
#include <deal.II/fe/mapping_fe.h>
#include <deal.II/fe/mapping_q.h>
#include <deal.II/fe/mapping_q_cache.h>
#include <deal.II/numerics/vector_tools.h>

#include <sarcomere/mesh/mesh.h>
#include <sarcomere/solver/discretisation.h>

#include <algorithm>

namespace sarcomere
{
  namespace
  {
    // The Dirichlet displacement as a function with the FE's components
    // (the pressure component, if any, is never constrained).
    class DirichletFunction : public Function<3>
    {
    public:
      DirichletFunction(const SpaceTimeFunction &u_D,
                        const double             t,
                        const unsigned int       n_components)
        : Function<3>(n_components)
        , u_D(u_D)
        , t(t)
      {}
      double
      value(const Point<3> &x, const unsigned int c) const override
      {
        return is_displacement(c) ? u_D.value(x, t, c) : 0.;
      }

    private:
      const SpaceTimeFunction &u_D;
      const double             t;
    };
  } // namespace

  Discretisation::Discretisation(const Scene &scene)
    : mpi_communicator(MPI_COMM_WORLD)
    // Every rank holds the whole mesh (vertex-indexed fibre and activation
    // files keep their meaning); cells are partitioned with METIS, and each
    // rank keeps only one layer of ghost cells around its own.
    , triangulation(mpi_communicator,
                    Triangulation<3>::none,
                    /*allow_artificial_cells=*/true)
    , dof_handler(triangulation)
    , scene(scene)
    , mixed_(has_pressure_field(scene.materials.incompressibility))
  {
    dirichlet_displacement = std::make_unique<SpaceTimeFunction>(
      scene.boundary_conditions.dirichlet_displacement,
      3,
      "Boundary conditions/Dirichlet displacement");
  }

  Discretisation::~Discretisation()
  {
    dof_handler.clear();
  }

  void
  Discretisation::make_finite_element()
  {
    const unsigned int k       = scene.finite_element.degree;
    const unsigned int n_gauss = k + 1 + scene.finite_element.extra_quadrature;
    if (triangulation.all_reference_cells_are_simplex())
      {
        mapping    = std::make_unique<MappingFE<3>>(FE_SimplexP<3>(1));
        linear_fe  = std::make_unique<FE_SimplexP<3>>(1);
        fe         = mixed_ ? std::make_unique<FESystem<3>>(FE_SimplexP<3>(k),
                                                    3,
                                                    FE_SimplexP<3>(k - 1),
                                                    1) :
                              std::make_unique<FESystem<3>>(FE_SimplexP<3>(k), 3);
        quadrature = QGaussSimplex<3>(std::min(n_gauss, 4u));
        face_quadrature = QGaussSimplex<2>(std::min(n_gauss, 4u));
        description_ =
          "P" +
          (mixed_ ? std::to_string(k) + "/P" + std::to_string(k - 1) :
                    std::to_string(k)) +
          " tetrahedra";
      }
    else
      {
        // Quadratic geometry on curved meshes (the ellipsoid) even for Q1,
        // unless Finite element/Mapping degree says otherwise.
        // The reference configuration never moves: the mapping's support
        // points (from the manifold, the same numbers as MappingQ's) are
        // computed once, not at every FEValues::reinit of every assembly.
        const unsigned int mapping_degree =
          scene.finite_element.mapping_degree > 0 ?
            scene.finite_element.mapping_degree :
          scene.mesh.type == "truncated ellipsoid" ? std::max(k, 2u) :
                                                     k;
        auto cache = std::make_unique<MappingQCache<3>>(mapping_degree);
        cache->initialize(MappingQ<3>(mapping_degree), triangulation);
        mapping         = std::move(cache);
        linear_fe       = std::make_unique<FE_Q<3>>(1);
        fe              = mixed_ ?
                            std::make_unique<FESystem<3>>(FE_Q<3>(k), 3, FE_Q<3>(k - 1), 1) :
                            std::make_unique<FESystem<3>>(FE_Q<3>(k), 3);
        quadrature      = QGauss<3>(n_gauss);
        face_quadrature = QGauss<2>(n_gauss);
        description_ =
          "Q" +
          (mixed_ ? std::to_string(k) + "/Q" + std::to_string(k - 1) :
                    std::to_string(k)) +
          " hexahedra";
      }
    if (scene.materials.incompressibility == Incompressibility::penalty)
      description_ += ", volumetric penalty";
    else if (scene.materials.incompressibility ==
             Incompressibility::mixed_penalty)
      description_ += ", mixed volumetric penalty";
  }

  void
  Discretisation::setup()
  {
    make_mesh(scene.mesh, triangulation);
    scene.boundary_conditions.check_against(triangulation);
    const auto ids = triangulation.get_boundary_ids();
    for (const Cavity &cavity : scene.cavities)
      for (const auto id : cavity.boundary_ids)
        AssertThrow(std::find(ids.begin(), ids.end(), id) != ids.end(),
                    ExcMessage("Cavities/Boundary ids: the cavity '" +
                               cavity.name + "' names boundary id " +
                               std::to_string(id) +
                               ", which the mesh does not have."));
    make_finite_element();
    dof_handler.distribute_dofs(*fe);

    // Displacement DoFs first, then pressure DoFs: the blocks of the
    // Jacobian [A B^T; B 0] (doc/solvers.md).
    std::vector<unsigned int> block_component(fe->n_components(), 0);
    if (mixed_)
      block_component[3] = 1;
    DoFRenumbering::component_wise(dof_handler, block_component);
    dofs_per_block =
      DoFTools::count_dofs_per_fe_block(dof_handler, block_component);
    owned_dofs = dof_handler.locally_owned_dofs();
    DoFTools::extract_locally_relevant_dofs(dof_handler, relevant_dofs);
    owned_partitioning.clear();
    relevant_partitioning.clear();
    types::global_dof_index start = 0;
    for (const auto n : dofs_per_block)
      {
        owned_partitioning.push_back(owned_dofs.get_view(start, start + n));
        relevant_partitioning.push_back(
          relevant_dofs.get_view(start, start + n));
        start += n;
      }

    zero_constraints.clear();
    zero_constraints.reinit(relevant_dofs);
    add_dirichlet_constraints(Functions::ZeroFunction<3>(fe->n_components()),
                              zero_constraints);
    zero_constraints.close();

    sparsity_pattern.reinit(owned_partitioning,
                            owned_partitioning,
                            relevant_partitioning,
                            mpi_communicator);
    DoFTools::make_sparsity_pattern(dof_handler,
                                    sparsity_pattern,
                                    zero_constraints,
                                    false,
                                    Utilities::MPI::this_mpi_process(
                                      mpi_communicator));
    sparsity_pattern.compress();
  }

  void
  Discretisation::reinit_owned(VectorType &v) const
  {
    v.reinit(owned_partitioning, mpi_communicator);
  }

  void
  Discretisation::reinit_ghosted(VectorType &v) const
  {
    v.reinit(owned_partitioning, relevant_partitioning, mpi_communicator);
  }

  AffineConstraints<double>
  Discretisation::dirichlet_constraints(const double t) const
  {
    const DirichletFunction u_D(*dirichlet_displacement, t, fe->n_components());
    AffineConstraints<double> constraints(relevant_dofs);
    add_dirichlet_constraints(u_D, constraints);
    constraints.close();
    return constraints;
  }

  void
  Discretisation::add_dirichlet_constraints(
    const Function<3>         &values,
    AffineConstraints<double> &constraints) const
  {
    for (const auto &[id, mask] : scene.boundary_conditions.dirichlet)
      {
        std::vector<bool> component_mask(fe->n_components(), false);
        for (unsigned int d = 0; d < 3; ++d)
          component_mask[d] = mask[d];
        VectorTools::interpolate_boundary_values(*mapping,
                                                 dof_handler,
                                                 id,
                                                 values,
                                                 constraints,
                                                 ComponentMask(component_mask));
      }
  }
} // namespace sarcomere
