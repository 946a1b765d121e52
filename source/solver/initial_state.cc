#include <deal.II/lac/precondition.h>
#include <deal.II/lac/solver_cg.h>
#include <deal.II/lac/solver_control.h>
#include <deal.II/lac/trilinos_precondition.h>
#include <deal.II/numerics/vector_tools.h>

#include <sarcomere/solver/initial_state.h>
#include <sarcomere/utilities/input.h>
#include <sarcomere/utilities/space_time_function.h>

#include <cmath>

namespace sarcomere
{
  namespace
  {
    // A displacement field of three expressions, with the FE's components
    // (the pressure component, if any, is zero).
    class DisplacementField : public Function<3>
    {
    public:
      DisplacementField(const SpaceTimeFunction &field,
                        const unsigned int       n_components)
        : Function<3>(n_components)
        , field(field)
      {}
      double
      value(const Point<3> &x, const unsigned int c) const override
      {
        if (!is_displacement(c))
          return 0.;
        const double value = field.value(x, 0., c);
        AssertThrow(std::isfinite(value),
                    ExcMessage("is not finite at the point (" +
                               Utilities::to_string(x[0]) + ", " +
                               Utilities::to_string(x[1]) + ", " +
                               Utilities::to_string(x[2]) + ")."));
        return value;
      }

    private:
      const SpaceTimeFunction &field;
    };

    void
    interpolate(const std::string    &expression,
                const std::string    &entry,
                const Discretisation &d,
                VectorType           &v)
    {
      d.reinit_owned(v);
      const SpaceTimeFunction field(expression, 3, entry);
      try
        {
          VectorTools::interpolate(*d.mapping,
                                   d.dof_handler,
                                   DisplacementField(field,
                                                     d.fe->n_components()),
                                   v);
        }
      catch (const std::exception &exc)
        {
          AssertThrow(false, ExcMessage(entry + " " + error_message(exc)));
        }
    }
  } // namespace

  void
  initial_state(const Scene          &scene,
                const Discretisation &discretisation,
                VectorType           &u,
                VectorType           &v)
  {
    const auto &parameters = scene.time_integration;
    interpolate(parameters.initial_displacement,
                "Time integration/Initial displacement",
                discretisation,
                u);
    interpolate(parameters.initial_velocity,
                "Time integration/Initial velocity",
                discretisation,
                v);
  }

  VectorType
  initial_acceleration(Assembler            &assembler,
                       const Discretisation &discretisation,
                       const VectorType     &f)
  {
    VectorType a;
    discretisation.reinit_owned(a);
    if (f.block(0).linfty_norm() == 0)
      return a;
    MatrixType mass;
    mass.reinit(discretisation.sparsity_pattern);
    assembler.assemble_mass_matrix(mass, discretisation.zero_constraints);
    TrilinosWrappers::MPI::Vector rhs = f.block(0);
    rhs *= -1.;
    SolverControl control(1000, 1e-12 * rhs.l2_norm(), false, false);
    SolverCG<TrilinosWrappers::MPI::Vector> cg(control);
    TrilinosWrappers::PreconditionJacobi    jacobi;
    jacobi.initialize(mass.block(0, 0));
    cg.solve(mass.block(0, 0), a.block(0), rhs, jacobi);
    return a;
  }
} // namespace sarcomere
