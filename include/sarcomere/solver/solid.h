// The quasi-static, total-Lagrangian finite-strain problem (doc/equations.md):
// find u (and p) with R(u, p; t) = 0 at every time t_n. The driver composes
// the discretisation, the quadrature-point history, the assembler, the
// nonlinear solver, the step control and the postprocessors; run() is the
// time loop.
#ifndef sarcomere_solver_solid_h
#define sarcomere_solver_solid_h

#include <deal.II/base/conditional_ostream.h>
#include <deal.II/base/timer.h>

#include <sarcomere/circulation/circulation.h>
#include <sarcomere/output/vtu_output.h>
#include <sarcomere/postprocessing/active_stress.h>
#include <sarcomere/postprocessing/cavity_volume.h>
#include <sarcomere/postprocessing/energy_balance.h>
#include <sarcomere/postprocessing/prescribed_loads.h>
#include <sarcomere/postprocessing/solver_access.h>
#include <sarcomere/postprocessing/statistics.h>
#include <sarcomere/postprocessing/tracked_points.h>
#include <sarcomere/scene.h>
#include <sarcomere/solver/assembler.h>
#include <sarcomere/solver/checkpoint.h>
#include <sarcomere/solver/discretisation.h>
#include <sarcomere/solver/linear_algebra.h>
#include <sarcomere/solver/nonlinear_solver.h>
#include <sarcomere/solver/point_history.h>
#include <sarcomere/solver/step_control.h>

#include <memory>
#include <vector>

namespace sarcomere
{
  class Solid
  {
  public:
    explicit Solid(const Scene &scene);

    // The circulation behind the cavity, or nullptr.
    const Circulation *
    get_circulation() const
    {
      return circulation.get();
    }

    // Mesh, finite element, DoFs, matrices, quadrature-point history and
    // postprocessors; checks every input that refers to the mesh. Writes
    // nothing.
    void
    setup();

    // With `quiet`, run() prints no line per step (nor the opening line):
    // only the summary at the end.
    void
    set_quiet(const bool quiet);

    // The whole time loop with output; with `resume`, from the newest
    // checkpoint in Output/Directory. Call setup() first. Prints one line
    // per step (step, time, Newton iterations, residuals and, on a
    // terminal only, the estimated wall time left) and the summary.
    void
    run(const bool resume = false);

    // Solves for time t from the accepted state at the previous time. If
    // Newton converged, the step is accepted: the quadrature-point state is
    // committed and the time advances; otherwise nothing changes.
    NewtonReport
    solve_time_step(const double t);

    // Residual R(u; t) and, if `matrix` is given, dR/du, with `constraints`
    // (by default the homogeneous Dirichlet ones), for the step from the
    // last accepted time to t. For tests.
    void
    assemble(const VectorType                &u,
             const double                     t,
             VectorType                      *residual,
             MatrixType                      *matrix,
             const AffineConstraints<double> *constraints = nullptr);

    double
    get_time() const
    {
      return time;
    }
    const Discretisation &
    get_discretisation() const
    {
      return discretisation;
    }
    const DoFHandler<3> &
    get_dof_handler() const
    {
      return discretisation.dof_handler;
    }
    const Mapping<3> &
    get_mapping() const
    {
      return *discretisation.mapping;
    }
    const AffineConstraints<double> &
    get_zero_constraints() const
    {
      return discretisation.zero_constraints;
    }
    // The owned entries of the solution. A caller that changes them calls
    // solution_changed() before anything evaluates the solution.
    VectorType &
    get_solution()
    {
      return solution;
    }
    void
    solution_changed();
    // The assembler, e.g. for the cavity borders of the last assembly (for
    // tests).
    Assembler &
    get_assembler()
    {
      return assembler;
    }
    MatrixType &
    get_system_matrix()
    {
      return nonlinear_solver.jacobian();
    }

    // sigma1D at every quadrature point of the last accepted state.
    std::vector<double>
    active_stresses() const;
    double
    cavity_volume() const;
    std::vector<Point<3>>
    point_positions() const;

  private:
    // Everything needed to continue the run from this accepted step, and
    // back.
    Checkpoint
    checkpoint(const unsigned int step,
               const unsigned int n_newton,
               const StepControl &step_control) const;
    void
    restore(const Checkpoint &checkpoint,
            unsigned int     &step,
            unsigned int     &n_newton,
            StepControl      &step_control);

    // The columns of statistics.csv and a row of them for the accepted
    // state.
    std::vector<StatisticsColumn>
    statistics_columns() const;
    std::vector<double>
    statistics_row(const unsigned int step, const NewtonReport &report) const;

    void
    print_beat_summary() const;

    // The start of the step to t (Nonlinear solver/Predictor) in `solution`;
    // returns the cavity pressure to start from.
    double
    predict(const double t);
    // Remembers the accepted state `start` before the step to t.
    void
    accept_step(const VectorType &start, const double t);

    const Scene           &scene;
    ConditionalOStream     pcout;    // rank 0
    ConditionalOStream     progress; // rank 0 unless quiet
    mutable TimerOutput    timer;
    Discretisation         discretisation;
    QuadraturePointHistory point_history;
    Assembler              assembler;
    NonlinearSolver        nonlinear_solver;
    VectorType             solution;         // owned entries
    VectorType             ghosted_solution; // for the postprocessors
    double                 time = 0;         // the last accepted time
    // The accepted state before the last step, for the extrapolation.
    VectorType                   previous_solution;
    double                       previous_step     = 0;
    double                       previous_pressure = 0;
    CardiacPhase                 previous_phase    = CardiacPhase::filling;
    SolverAccess                 access;
    std::unique_ptr<Circulation> circulation; // with Circulation/Model
    EnergyBalance *energy_balance = nullptr;  // one of the postprocessors

    std::vector<std::unique_ptr<Postprocessor>> postprocessors;
    std::unique_ptr<TrackedPoints>              tracked_points;
    StatisticsFile                              statistics;
    std::unique_ptr<VTUOutput>                  vtu_output;
  };
} // namespace sarcomere

#endif
