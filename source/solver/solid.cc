#include <deal.II/base/mpi.h>
#include <deal.II/grid/grid_tools.h>

#include <sarcomere/base/collective.h>
#include <sarcomere/couplings/coupling.h>
#include <sarcomere/output/run_directory.h>
#include <sarcomere/postprocessing/active_stress.h>
#include <sarcomere/postprocessing/cavity_volume.h>
#include <sarcomere/solver/initial_state.h>
#include <sarcomere/solver/solid.h>
#include <sarcomere/utilities/input.h>
#include <sarcomere/utilities/output_file.h>

#include <iomanip>
#include <sstream>

namespace sarcomere
{
  Solid::Solid(const Scene &scene)
    : scene(scene)
    , pcout(std::cout, Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0)
    , progress(std::cout, Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0)
    , timer(pcout,
            scene.output.print_timing ? TimerOutput::summary :
                                        TimerOutput::never,
            TimerOutput::wall_times)
    , discretisation(scene)
    , assembler(scene, discretisation, point_history, timer)
    , nonlinear_solver(scene, discretisation, assembler, timer)
    , integrator(discretisation,
                 scene.time_integration,
                 scene.nonlinear_solver.extrapolate)
    , coupling(scene.coupling ? scene.coupling->clone() : nullptr)
    , access(scene,
             discretisation,
             point_history,
             ghosted_solution,
             integrator.velocity(),
             volumes,
             pressures,
             time)
  {}

  Solid::~Solid() = default;

  void
  Solid::setup()
  {
    discretisation.setup();
    discretisation.reinit_owned(solution);
    discretisation.reinit_ghosted(ghosted_solution);
    scene.active_law->check_inputs(vertex_points(discretisation.triangulation),
                                   sample_times(scene.time.end_time,
                                                scene.time.time_step));
    point_history.setup(scene, discretisation);
    VectorType velocity;
    initial_state(scene, discretisation, solution, velocity);
    ghosted_solution = solution;
    integrator.initialize(solution, velocity, 0.);
    // The force scale of the nonlinear solver is that of the stiffness (a
    // unit strain), not of the inertia of a short step.
    StepKinematics static_step = integrator.kinematics(scene.time.time_step);
    static_step.inertia_offset = nullptr;
    assembler.set_step(integrator.step_to(scene.time.time_step), static_step);
    nonlinear_solver.setup();
    assembler.set_step(integrator.step_to(scene.time.time_step),
                       integrator.kinematics(scene.time.time_step));
    length_scale = 1e-3 * GridTools::diameter(discretisation.triangulation);
    volumes =
      measure_cavity_volumes(discretisation, ghosted_solution, scene.cavities);
    if (coupling)
      {
        coupling->initialize({[&] {
                                std::vector<std::string> names;
                                for (const Cavity &cavity : scene.cavities)
                                  names.push_back(cavity.name);
                                return names;
                              }(),
                              nonlinear_solver.reference_cavity_volumes(),
                              nonlinear_solver.cavity_volume_stiffness(),
                              scene.activation.heart_period});
        nonlinear_solver.set_coupling(coupling.get());
        pressures = coupling->pressure_guess(0.);
      }
    if (integrator.dynamic())
      start_dynamics();
    report = std::make_unique<RunReport>(
      access,
      coupling.get(),
      nonlinear_solver.get_linear_solver().is_iterative());
    if (scene.output.write_vtu)
      vtu_output = std::make_unique<VTUOutput>(access);
  }

  // The forces f_0 of the initial state at t = 0 and the acceleration a_0
  // that balances them (eq. D.4 at t = 0).
  void
  Solid::start_dynamics()
  {
    assembler.set_step(integrator.step_to(time), integrator.kinematics(time));
    const VectorType &f = assembler.static_forces(solution, pressures);
    integrator.set_initial_forces(
      f, initial_acceleration(assembler, discretisation, f));
    assembler.set_step(integrator.step_to(time + scene.time.time_step),
                       integrator.kinematics(time + scene.time.time_step));
  }

  NewtonReport
  Solid::solve_time_step(const double t)
  {
    const TrialStep trial = try_step(t, nullptr);
    if (trial.newton.converged)
      accept_step(t);
    else
      discard_step();
    return trial.newton;
  }

  Solid::TrialStep
  Solid::try_step(const double t, const StepControl *control)
  {
    const StepInfo step = integrator.step_to(t);
    assembler.set_step(step, integrator.kinematics(t));
    if (coupling)
      coupling->start_step(step);
    const bool adaptive = control && control->adaptive();
    // Solve; with a coupling that says so (valves), again with its new
    // equations (H.5).
    TrialStep     trial;
    NewtonReport &report        = trial.newton;
    bool          phase_changed = false;
    while (true)
      {
        const double factor = integrator.extrapolation(
          t, !coupling || coupling->allows_extrapolation());
        integrator.predict(solution, factor);
        trial_pressures =
          coupling ? coupling->pressure_guess(factor) : std::vector<double>();
        const NewtonReport attempt =
          nonlinear_solver.solve(solution, trial_pressures);
        report.converged = attempt.converged;
        report.iterations += attempt.iterations;
        report.jacobian_updates += attempt.jacobian_updates;
        report.linear_iterations += attempt.linear_iterations;
        report.residuals       = attempt.residuals;
        report.failure         = attempt.failure;
        report.solver_messages = attempt.solver_messages;
        if (!report.converged)
          return trial;
        ghosted_solution = solution;
        trial_volumes    = measure_cavity_volumes(discretisation,
                                               ghosted_solution,
                                               scene.cavities);
        if (!coupling || !coupling->redo_step(trial_volumes, trial_pressures))
          break;
        phase_changed        = true;
        trial.event_at_start = coupling->event_fraction() > 0;
        // A valve event further than the event tolerance from the start of
        // the step: end the step just before it instead.
        const double before = coupling->event_fraction() * step.dt();
        if (adaptive && before > control->event_tolerance())
          {
            trial.event_step = before - 0.5 * control->event_tolerance();
            return trial;
          }
      }
    if (adaptive && !phase_changed &&
        (!coupling || coupling->allows_extrapolation()))
      estimate_error(t, trial);
    return trial;
  }

  void
  Solid::estimate_error(const double t, TrialStep &trial) const
  {
    const double tolerance = scene.time.tolerance;
    const double e_u       = integrator.local_error(solution, t);
    if (e_u < 0)
      return;
    const double u_scale =
      std::max(solution.block(0).linfty_norm(), length_scale);
    trial.error = e_u / (tolerance * u_scale);
    trial.order = integrator.error_order();
    // The largest relative error decides, with its power of dt.
    const auto raise = [&trial](const double e, const unsigned int order) {
      if (e > trial.error)
        {
          trial.error = e;
          trial.order = order;
        }
    };
    // The coupling's own states (eq. T.2).
    if (coupling && integrator.step_ratio(t) > 0)
      raise(coupling->local_error(trial_volumes,
                                  trial_pressures,
                                  integrator.step_ratio(t)) /
              tolerance,
            2);
    // The cavity pressures against their linear predictor (eq. T.2), in
    // the quasi-static scheme; in a dynamic one the pressure that holds an
    // isovolumic phase oscillates from step to step about the volume
    // constraint (it is its Lagrange multiplier), and only the motion is
    // estimated.
    if (!coupling || integrator.dynamic() || integrator.step_ratio(t) == 0)
      return;
    const std::vector<double> guess =
      coupling->pressure_guess(integrator.step_ratio(t));
    for (unsigned int k = 0; k < guess.size(); ++k)
      {
        const double scale = std::max({pressure_scale,
                                       coupling->pressure_scale(),
                                       std::abs(trial_pressures[k])});
        if (scale == 0)
          continue;
        raise(std::abs(trial_pressures[k] - guess[k]) / (tolerance * scale), 2);
      }
  }

  void
  Solid::accept_step(const double t)
  {
    // The static forces before the commit: they are those of the step.
    const VectorType &forces =
      integrator.dynamic() ?
        assembler.static_forces(solution, trial_pressures) :
        solution;
    const VectorType f = forces;
    assembler.commit(solution);
    integrator.accept(solution, f, t);
    volumes = trial_volumes;
    if (coupling)
      {
        coupling->commit(volumes, trial_pressures);
        pressures = trial_pressures;
        for (const double p : pressures)
          pressure_scale = std::max(pressure_scale, std::abs(p));
      }
    time             = t;
    ghosted_solution = solution;
  }

  void
  Solid::discard_step()
  {
    integrator.predict(solution, 0.);
    ghosted_solution = solution;
  }

  void
  Solid::solution_changed()
  {
    ghosted_solution = solution;
    integrator.initialize(solution, time);
    nonlinear_solver.forget_jacobian();
  }

  void
  Solid::assemble(const VectorType                &u,
                  const double                     t,
                  VectorType                      *residual,
                  MatrixType                      *matrix,
                  const AffineConstraints<double> *constraints)
  {
    nonlinear_solver.forget_jacobian();
    assembler.set_step(integrator.step_to(t), integrator.kinematics(t));
    assembler.assemble(u,
                       residual,
                       matrix,
                       constraints ? *constraints :
                                     discretisation.zero_constraints);
  }

  std::vector<double>
  Solid::active_stresses() const
  {
    return ActiveStressStatistics(access).stresses();
  }

  std::vector<Point<3>>
  Solid::point_positions() const
  {
    return report->point_positions();
  }

  void
  Solid::save(StateMap &state) const
  {
    integrator.save(state);
    point_history.save(state);
    nonlinear_solver.save(state);
    state["cavities/volumes"]        = volumes;
    state["cavities/pressures"]      = pressures;
    state["cavities/pressure scale"] = {pressure_scale};
    if (coupling)
      coupling->save(state);
    report->save(state);
  }

  void
  Solid::load(const StateMap &state)
  {
    integrator.load(state, solution);
    ghosted_solution = solution;
    time             = integrator.time();
    point_history.load(state);
    volumes   = state_entry(state, "cavities/volumes", volumes.size());
    pressures = state_entry(state, "cavities/pressures", pressures.size());
    // Checkpoints from before adaptive steps have no pressure scale.
    pressure_scale = 0;
    for (const double p : pressures)
      pressure_scale = std::max(pressure_scale, std::abs(p));
    if (state.count("cavities/pressure scale"))
      pressure_scale = state_entry(state, "cavities/pressure scale", 1)[0];
    if (coupling)
      coupling->load(state);
    assembler.set_step(integrator.step_to(time), integrator.kinematics(time));
    nonlinear_solver.load(state);
    report->load(state);
  }

  void
  Solid::run(const bool resume)
  {
    const MPI_Comm comm = discretisation.mpi_communicator;
    progress << report->opening_line(
                  nonlinear_solver.get_linear_solver().description())
             << std::endl;
    // Rank 0 holds the lock and writes the statistics and the records.
    const RunDirectory directory(scene.output.directory, comm);
    const std::string  statistics_file = directory.path("statistics.csv");

    Timer        wall_clock;
    StepControl  step_control(scene.time);
    unsigned int step     = 0;
    unsigned int n_newton = 0;
    // What a checkpoint records of the scene, and a resume compares (it
    // reads every data file: only when checkpoints are read or written).
    const auto fingerprint =
      resume || scene.output.checkpoint_interval > 0 ?
        scene_fingerprint(scene.entries, scene.data_files()) :
        std::map<std::string, std::string>();
    if (resume)
      {
        const Checkpoint  c = directory.read_checkpoint();
        const std::string difference =
          fingerprint_difference(c.scene, fingerprint, scene.defaults);
        AssertThrow(difference.empty(),
                    ExcMessage("--resume: the checkpoint in " +
                               scene.output.directory +
                               " was written by another scene (" + difference +
                               "); only Time/End time and the Output entries "
                               "may change on a resume."));
        collectively(
          comm,
          [&]() {
            load(c.state);
            step_control.load(c.state);
            n_newton = state_entry(c.state, "run/newton iterations", 1)[0];
          },
          "--resume: the checkpoint of another rank does not fit this scene.");
        step = c.step;
        if (vtu_output)
          vtu_output->set_records(c.pvd_records);
        report->resume(statistics_file, c.statistics_rows);
        progress << "resuming at step " << step << ", t = " << time
                 << std::endl;
      }
    else
      {
        // The folder holds the results of one run: this one.
        directory.clear_results();
        // The initial state is the row of step 0.
        report->start(statistics_file);
        report->add_row(0, NewtonReport());
        if (vtu_output)
          vtu_output->write(0);
      }
    const bool   show_time_left = output_is_a_terminal();
    Timer        loop_clock;
    const double loop_start = time;
    while (!step_control.finished(time))
      {
        const double    t_new  = step_control.next_time(time);
        const TrialStep trial  = try_step(t_new, &step_control);
        const auto     &result = trial.newton;
        if (trial.event_step > 0)
          {
            discard_step();
            step_control.shorten(trial.event_step);
            progress << "step to t = " << t_new << " repeated to end before "
                     << "a valve event at t = " << time + trial.event_step
                     << std::endl;
            continue;
          }
        if (!result.converged)
          {
            discard_step();
            step_control.reject(t_new, failure_reason(result));
            progress << rejected_step_line(t_new,
                                           result,
                                           step_control.step_size())
                     << std::endl;
            continue;
          }
        if (!step_control.accept(trial.error, trial.order))
          {
            discard_step();
            progress << "step to t = " << t_new << " repeated with the step "
                     << step_control.step_size() << ": local error "
                     << std::setprecision(2) << trial.error
                     << " times the tolerance" << std::setprecision(6)
                     << std::endl;
            continue;
          }
        accept_step(t_new);
        if (trial.event_at_start)
          step_control.restart_after_event();
        ++step;
        n_newton += result.iterations;
        progress << report->step_line(step,
                                      result,
                                      show_time_left ?
                                        time_left(loop_clock.wall_time(),
                                                  time - loop_start,
                                                  scene.time.end_time - time) :
                                        "")
                 << std::endl;
        report->add_row(step, result);
        if (vtu_output &&
            (step % scene.output.interval == 0 || step_control.finished(time)))
          {
            TimerOutput::Scope timer_section(timer, "Output");
            vtu_output->write(step);
          }
        if (scene.output.checkpoint_interval > 0 &&
            step % scene.output.checkpoint_interval == 0)
          {
            TimerOutput::Scope timer_section(timer, "Checkpoint");
            Checkpoint         c;
            c.step            = step;
            c.time            = time;
            c.statistics_rows = report->n_rows();
            if (vtu_output)
              c.pvd_records = vtu_output->records();
            save(c.state);
            step_control.save(c.state);
            c.state["run/newton iterations"] = {double(n_newton)};
            c.scene                          = fingerprint;
            directory.write_checkpoint(c);
          }
      }
    // Every rank takes part in the collective measurements of the summary;
    // the first prints it.
    std::ostringstream summary;
    report->print_summary(summary, step, n_newton);
    if (step_control.adaptive())
      summary << "  adaptive steps: " << step_control.error_rejections()
              << " repeated for their error, " << step_control.event_retries()
              << " shortened for a valve event\n";
    pcout << summary.str();
    // The same words in the results folder (doc/output.md).
    if (Utilities::MPI::this_mpi_process(comm) == 0)
      write_file_atomically(directory.path("summary.txt"),
                            [&](std::ostream &out) { out << summary.str(); });
    if (scene.output.print_timing && !quiet_run)
      pcout << "  wall time " << std::setprecision(3) << wall_clock.wall_time()
            << " s" << std::endl;
  }
} // namespace sarcomere
