#include <deal.II/base/quadrature_lib.h>
#include <deal.II/dofs/dof_tools.h>
#include <deal.II/fe/fe_q.h>
#include <deal.II/fe/fe_simplex_p.h>
#include <deal.II/fe/mapping_fe.h>
#include <deal.II/fe/mapping_q.h>
#include <deal.II/lac/dynamic_sparsity_pattern.h>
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
      DirichletFunction(const FunctionParser<3> &u_D,
                        const unsigned int       n_components)
        : Function<3>(n_components)
        , u_D(u_D)
      {}
      double
      value(const Point<3> &x, const unsigned int c) const override
      {
        return c < 3 ? u_D.value(x, c) : 0.;
      }

    private:
      const FunctionParser<3> &u_D;
    };
  } // namespace

  Discretisation::Discretisation(const Scene &scene)
    : dof_handler(triangulation)
    , scene(scene)
    , mixed_(scene.materials.incompressibility == Incompressibility::exact)
  {
    dirichlet_displacement =
      make_function_parser<3>(scene.boundary_conditions.dirichlet_displacement,
                              3,
                              "x,y,z,t",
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
        // Quadratic geometry on curved meshes (the ellipsoid) even for Q1.
        mapping = std::make_unique<MappingQ<3>>(
          scene.mesh.type == "truncated ellipsoid" ? std::max(k, 2u) : k);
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
  }

  void
  Discretisation::setup()
  {
    make_mesh(scene.mesh, triangulation);
    scene.boundary_conditions.check_against(triangulation);
    const auto ids = triangulation.get_boundary_ids();
    for (const auto id : scene.output.cavity_ids)
      AssertThrow(std::find(ids.begin(), ids.end(), id) != ids.end(),
                  ExcMessage(
                    "Postprocessing/Cavity boundary ids names boundary id " +
                    std::to_string(id) + ", which the mesh does not have."));
    make_finite_element();
    dof_handler.distribute_dofs(*fe);

    zero_constraints.clear();
    add_dirichlet_constraints(Functions::ZeroFunction<3>(fe->n_components()),
                              zero_constraints);
    zero_constraints.close();

    DynamicSparsityPattern dsp(dof_handler.n_dofs());
    DoFTools::make_sparsity_pattern(dof_handler, dsp, zero_constraints, false);
    sparsity_pattern.copy_from(dsp);
  }

  AffineConstraints<double>
  Discretisation::dirichlet_constraints(const double t) const
  {
    dirichlet_displacement->set_time(t);
    const DirichletFunction   u_D(*dirichlet_displacement, fe->n_components());
    AffineConstraints<double> constraints;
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
