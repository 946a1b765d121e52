// The quasi-static, total-Lagrangian finite-strain problem (doc/equations.md):
// find u (and p) with  R(u, p; t) = 0  at every time t_n, by KINSOL's Newton
// method with the exact (AD) Jacobian and a sparse direct solver.
#ifndef sarcomere_solver_solid_h
#define sarcomere_solver_solid_h

#include <deal.II/base/function_parser.h>
#include <deal.II/base/quadrature.h>
#include <deal.II/base/quadrature_point_data.h>
#include <deal.II/base/timer.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/fe/fe_system.h>
#include <deal.II/fe/mapping.h>
#include <deal.II/grid/tria.h>
#include <deal.II/lac/affine_constraints.h>
#include <deal.II/lac/sparse_direct.h>
#include <deal.II/lac/sparse_matrix.h>
#include <deal.II/lac/sparsity_pattern.h>
#include <deal.II/lac/vector.h>

#include <sarcomere/active_laws/bcs_law.h>
#include <sarcomere/fibres/fibres.h>
#include <sarcomere/postprocessing/statistics.h>
#include <sarcomere/scene.h>

#include <memory>
#include <string>
#include <vector>

namespace sarcomere
{
  using namespace dealii;

  // Geometric data at every quadrature point (CellDataStorage).
  struct QuadraturePointData
  {
    Tensor<1, 3> fibre; // f0, unit length
  };

  // State of the sarcomere law at a quadrature point: kept only in scenes
  // with Active law/Type = BCS. `state` is the committed state at the last
  // accepted time; it changes only when a step is accepted.
  struct SarcomerePoint
  {
    double   depolarization_time;       // Td
    double   action_potential_duration; // APD
    BCSState state;
    double   stress = 0; // sigma1D of the committed state
  };

  // What one Newton solve did.
  struct NewtonReport
  {
    bool                converged  = false;
    unsigned int        iterations = 0;
    std::vector<double> residuals; // max-norm at each Jacobian set-up, then final
  };

  class Solid
  {
  public:
    explicit Solid(const Scene &scene);
    ~Solid();

    // Mesh, finite element, DoFs, matrices, quadrature-point data; checks
    // every input that refers to the mesh. Writes nothing.
    void
    setup();

    // The whole time loop with output. Call setup() first.
    void
    run();

    // Solves for time t starting from the current solution (the accepted
    // state at the previous time). If Newton converged, the step is
    // accepted: the quadrature-point state is committed and the time
    // advances; otherwise solution and state stay as they were.
    NewtonReport
    solve_time_step(const double t);

    // The last accepted time.
    double
    get_time() const
    {
      return time;
    }

    // sigma1D at every quadrature point of the last accepted state.
    std::vector<double>
    active_stresses() const;

    // Residual R(u; t) and, if `matrix` is given, its Jacobian dR/du, with
    // the constraints (by default the homogeneous Dirichlet ones) applied
    // by AffineConstraints::distribute_local_to_global. Public for tests.
    void
    assemble(const Vector<double>            &u,
             const double                     t,
             Vector<double>                  *residual,
             SparseMatrix<double>            *matrix,
             const AffineConstraints<double> *constraints = nullptr);

    const DoFHandler<3> &
    get_dof_handler() const
    {
      return dof_handler;
    }
    Vector<double> &
    get_solution()
    {
      return solution;
    }
    SparseMatrix<double> &
    get_system_matrix()
    {
      return system_matrix;
    }
    const Mapping<3> &
    get_mapping() const
    {
      return *mapping;
    }
    const AffineConstraints<double> &
    get_zero_constraints() const
    {
      return zero_constraints;
    }
    // Volume of the cavity enclosed by Postprocessing/Cavity boundary ids and
    // the closing plane through the Cavity base point (eq. 5.1).
    double
    cavity_volume() const;

    // Deformed position of the labelled points of Postprocessing/Points.
    std::vector<Point<3>>
    point_positions() const;

    // The Dirichlet constraints with the prescribed values at time t.
    AffineConstraints<double>
    dirichlet_constraints(const double t) const;

  private:
    struct ScratchData;
    struct CopyData;

    void
    make_finite_element();
    // Constraints of Boundary conditions/Dirichlet with the given values.
    void
    add_dirichlet_constraints(const Function<3> &values,
                              AffineConstraints<double> &constraints) const;
    void
    setup_quadrature_point_data();
    void
    locate_points();
    void
    local_assemble(const typename DoFHandler<3>::active_cell_iterator &cell,
                   ScratchData                                         &scratch,
                   CopyData                                            &copy,
                   const Vector<double>                                &u,
                   const double                                         t,
                   const bool tangent) const;
    // sigma1D and dsigma1D/de1D at a quadrature point for the step from
    // the accepted time to t; `trial` receives the BCS trial state.
    std::pair<double, double>
    active_fibre_stress(const SarcomerePoint *point,
                        const Point<3>       &x,
                        const double          e1D,
                        const double          t,
                        BCSState             *trial) const;
    void
    commit_quadrature_point_state(const double t);
    void
    output_results(const unsigned int step, const double t);
    std::vector<double>
    statistics_values(const double t, const NewtonReport &report) const;

    const Scene &scene;
    std::string  description;

    Triangulation<3>                  triangulation;
    std::unique_ptr<Mapping<3>>       mapping;
    std::unique_ptr<FESystem<3>>      fe;
    std::unique_ptr<FiniteElement<3>> cell_data_fe; // DG0 fields for output
    DoFHandler<3>                     dof_handler;
    DoFHandler<3>                     cell_data_dof_handler;
    Quadrature<3>                     quadrature;
    Quadrature<2>                     face_quadrature;
    bool                              mixed;

    AffineConstraints<double> zero_constraints;
    SparsityPattern           sparsity_pattern;
    SparseMatrix<double>      system_matrix;
    SparseDirectUMFPACK       jacobian_factorization;
    Vector<double>            solution;

    std::unique_ptr<FiniteElement<3>>   linear_fe; // Q1 or P1: vertex fields
    std::unique_ptr<FibreField>         fibres;
    std::unique_ptr<BCSLaw>             bcs_law;
    double                              time = 0;
    double force_scale = 0; // largest cell residual entry of the last assembly
    std::vector<std::string>            cell_field_names;
    std::unique_ptr<FunctionParser<3>>  dirichlet_displacement;
    std::unique_ptr<FunctionParser<3>>  pressure;
    std::unique_ptr<FunctionParser<3>>  active_tension;

    CellDataStorage<typename Triangulation<3>::cell_iterator,
                    QuadraturePointData>
      quadrature_point_data;
    CellDataStorage<typename Triangulation<3>::cell_iterator, SarcomerePoint>
      sarcomere_data;

    struct LocatedPoint
    {
      typename DoFHandler<3>::active_cell_iterator cell;
      Point<3>                                     reference_point;
    };
    std::vector<LocatedPoint> located_points;

    StatisticsFile                            statistics;
    std::vector<std::pair<double, std::string>> pvd_records;
    mutable TimerOutput                        timer;
  };
} // namespace sarcomere

#endif
