#include <deal.II/base/mpi.h>

#include <sarcomere/solver/solid.h>
#include <sarcomere/solver/step_control.h>
#include <sarcomere/utilities/output_file.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <iomanip>
#include <iostream>

#include <unistd.h>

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
    , access(scene, discretisation, point_history, ghosted_solution, time)
  {
    if (scene.circulation.enabled)
      circulation = std::make_unique<Circulation>(scene.circulation);
  }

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
    assembler.set_step(0., scene.time.time_step);
    assembler.set_previous_solution(solution);
    nonlinear_solver.setup();
    if (circulation)
      {
        circulation->initialize(nonlinear_solver.reference_cavity_volume(),
                                nonlinear_solver.cavity_volume_stiffness());
        nonlinear_solver.set_circulation(circulation.get());
      }

    auto loads = std::make_unique<PrescribedLoads>(access);
    if (!loads->empty())
      postprocessors.push_back(std::move(loads));
    if (scene.active_law_name != "none")
      postprocessors.push_back(
        std::make_unique<ActiveStressStatistics>(access));
    if (!scene.output.cavity_ids.empty())
      postprocessors.push_back(std::make_unique<CavityVolume>(access));
    if (circulation)
      {
        auto energy    = std::make_unique<EnergyBalance>(access, *circulation);
        energy_balance = energy.get();
        postprocessors.push_back(std::move(energy));
      }
    tracked_points = std::make_unique<TrackedPoints>(access);
    statistics.set_columns(statistics_columns(), scene.output.units);
    if (scene.output.write_vtu)
      vtu_output = std::make_unique<VTUOutput>(access);
  }

  NewtonReport
  Solid::solve_time_step(const double t)
  {
    assembler.set_step(time, t);
    if (circulation)
      circulation->set_step(time, t);
    // Solve; with a circulation, in the phase of the last step, and if the
    // valves disagree with the result, again in the next phase (H.5).
    const VectorType start = solution;
    NewtonReport     report;
    double           volume = 0;
    while (true)
      {
        const double       p_guess = predict(t);
        const NewtonReport attempt =
          nonlinear_solver.solve(solution, t, p_guess);
        report.converged = attempt.converged;
        report.iterations += attempt.iterations;
        report.jacobian_updates += attempt.jacobian_updates;
        report.linear_iterations += attempt.linear_iterations;
        report.residuals = attempt.residuals;
        if (!report.converged || !circulation)
          break;
        ghosted_solution = solution;
        volume           = CavityVolume(access).volume();
        if (!circulation->valves_switch(volume,
                                        nonlinear_solver.cavity_pressure()))
          break;
        solution = start;
      }
    if (report.converged)
      {
        accept_step(start, t);
        assembler.commit(solution);
        if (circulation)
          circulation->commit(volume, nonlinear_solver.cavity_pressure());
        time = t;
      }
    else
      solution = start;
    ghosted_solution = solution;
    return report;
  }

  // The start of Newton's method for the step to t (Nonlinear
  // solver/Predictor): u_n, or u_n + dt_n+1/dt_n (u_n - u_n-1); returns the
  // cavity pressure to start from.
  double
  Solid::predict(const double t)
  {
    // Not across a change of phase: the last step's motion belongs to
    // another equation of the cavity.
    const bool extrapolate =
      scene.nonlinear_solver.extrapolate && previous_step > 0 &&
      previous_solution.size() == solution.size() &&
      (!circulation || (circulation->trial_phase() == circulation->phase() &&
                        previous_phase == circulation->phase()));
    const double ratio = extrapolate ? (t - time) / previous_step : 0.;
    if (extrapolate)
      solution.sadd(1. + ratio, -ratio, previous_solution);
    if (!circulation)
      return 0;
    const double p = circulation->pressure_guess();
    if (extrapolate && circulation->phase() != CardiacPhase::filling)
      return p + ratio * (p - previous_pressure);
    return p;
  }

  void
  Solid::accept_step(const VectorType &start, const double t)
  {
    previous_solution = start;
    previous_step     = t - time;
    previous_pressure = circulation ? circulation->pressure() : 0.;
    previous_phase = circulation ? circulation->phase() : CardiacPhase::filling;
  }

  void
  Solid::solution_changed()
  {
    ghosted_solution = solution;
    assembler.set_previous_solution(solution);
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
    assembler.set_step(time, t);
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

  double
  Solid::cavity_volume() const
  {
    return CavityVolume(access).volume();
  }

  std::vector<Point<3>>
  Solid::point_positions() const
  {
    return tracked_points->positions();
  }

  std::vector<StatisticsColumn>
  Solid::statistics_columns() const
  {
    std::vector<StatisticsColumn> columns = {
      {"step", Quantity::none, "accepted time step, 0 for the initial state"},
      {"time", Quantity::time, "time t of the accepted state"},
      {"newton_iterations",
       Quantity::none,
       "Newton iterations of the step (0 at step 0)"},
      {"jacobian_updates",
       Quantity::none,
       "Jacobian assemblies and factorisations of the step"},
      {"linear_iterations",
       Quantity::none,
       "linear solver iterations of the step: FGMRES iterations, or one "
       "per solve with the direct solver"},
      {"initial_residual",
       Quantity::force,
       "largest entry |R|_inf of the residual at the start of Newton's "
       "method (0 at step 0)"},
      {"final_residual",
       Quantity::force,
       "largest entry |R|_inf of the residual of the accepted state (0 at "
       "step 0)"}};
    if (circulation)
      columns.insert(
        columns.end(),
        {{"lv_pressure",
          Quantity::stress,
          "cavity (left ventricular) pressure"},
         {"lv_volume",
          Quantity::volume,
          "cavity volume the circulation sees (equal to cavity_volume)"},
         {"aortic_pressure",
          Quantity::stress,
          "pressure of the Windkessel (the aorta)"},
         {"aortic_flow",
          Quantity::flow,
          "flow from the cavity into the aorta (positive in ejection)"},
         {"phase",
          Quantity::none,
          "cardiac phase: 0 filling, 1 isovolumic contraction, 2 ejection, 3 "
          "isovolumic relaxation"}});
    for (const auto &postprocessor : postprocessors)
      for (const StatisticsColumn &column : postprocessor->columns())
        columns.push_back(column);
    for (const StatisticsColumn &column : tracked_points->columns())
      columns.push_back(column);
    return columns;
  }

  std::vector<double>
  Solid::statistics_row(const unsigned int  step,
                        const NewtonReport &report) const
  {
    const bool          solved = !report.residuals.empty(); // not step 0
    std::vector<double> row    = {double(step),
                                  time,
                                  double(report.iterations),
                                  double(report.jacobian_updates),
                                  double(report.linear_iterations),
                               solved ? report.residuals.front() : 0.,
                               solved ? report.residuals.back() : 0.};
    if (circulation)
      row.insert(row.end(),
                 {circulation->pressure(),
                  circulation->volume(),
                  circulation->aortic_pressure(),
                  circulation->aortic_flow(),
                  double(static_cast<unsigned int>(circulation->phase()))});
    for (const auto &postprocessor : postprocessors)
      for (const double value : postprocessor->values())
        row.push_back(value);
    for (const double value : tracked_points->values())
      row.push_back(value);
    return row;
  }

  namespace
  {
    constexpr double mmHg = 133.322387415; // Pa
    constexpr double mL   = 1e-6;          // m^3
  }                                        // namespace

  // EDV, ESV, SV, EF, peak and end-diastolic pressure, the aortic pressures
  // and the stroke work of each beat, with the change from the beat before.
  void
  Solid::print_beat_summary() const
  {
    const auto &beats = circulation->beats();
    pcout
      << "  beat    EDV     ESV     SV    EF   p_max   EDP   p_ao max/min  "
         "stroke work"
      << std::endl
      << "         [mL]    [mL]   [mL]   [%]  [mmHg] [mmHg]    [mmHg]       "
         "[J]"
      << std::endl;
    for (unsigned int i = 0; i < beats.size(); ++i)
      {
        const BeatSummary &b = beats[i];
        std::ostringstream line;
        line << std::fixed << std::setprecision(1) << "  " << std::setw(3)
             << b.beat + 1 << (b.complete ? ' ' : '*') << std::setw(7)
             << b.end_diastolic_volume / mL << std::setw(8)
             << b.end_systolic_volume / mL << std::setw(7)
             << b.stroke_volume() / mL << std::setw(6)
             << 100 * b.ejection_fraction() << std::setw(8)
             << b.peak_pressure / mmHg << std::setw(6)
             << b.end_diastolic_pressure / mmHg << std::setw(8)
             << b.aortic_systolic / mmHg << '/' << std::setw(5) << std::left
             << b.aortic_diastolic / mmHg << std::right << std::setprecision(4)
             << std::setw(9) << b.stroke_work;
        pcout << line.str() << std::endl;
        if (i == 0)
          continue;
        const BeatSummary &a      = beats[i - 1];
        const auto         change = [](const double now, const double before) {
          return 100 * (now - before) / std::abs(before);
        };
        std::ostringstream delta;
        delta << std::fixed << std::setprecision(2)
              << "       change from beat " << a.beat + 1 << " [%]: EDV "
              << change(b.end_diastolic_volume, a.end_diastolic_volume)
              << ", ESV "
              << change(b.end_systolic_volume, a.end_systolic_volume) << ", SV "
              << change(b.stroke_volume(), a.stroke_volume()) << ", EF "
              << change(b.ejection_fraction(), a.ejection_fraction())
              << ", p_max " << change(b.peak_pressure, a.peak_pressure)
              << ", EDP "
              << change(b.end_diastolic_pressure, a.end_diastolic_pressure);
        pcout << delta.str() << std::endl;
      }
    if (!beats.empty() && !beats.back().complete)
      pcout << "  (* the run ended before the end of this beat)" << std::endl;
  }

  void
  Solid::set_quiet(const bool quiet)
  {
    progress.set_condition(!quiet && pcout.is_active());
  }

  namespace
  {
    // The wall time left, estimated from the wall time and the simulated
    // time so far: "  left 1h02m", "  left 3m20s", "  left 12s".
    std::string
    time_left(const double wall_so_far,
              const double simulated_so_far,
              const double simulated_left)
    {
      if (!(simulated_so_far > 0) || !(wall_so_far > 0))
        return "";
      const double seconds =
        std::max(0., wall_so_far * simulated_left / simulated_so_far);
      if (!std::isfinite(seconds))
        return "";
      const long         s = std::lround(seconds);
      std::ostringstream out;
      out << "  left ";
      if (s >= 3600)
        out << s / 3600 << 'h' << std::setw(2) << std::setfill('0')
            << (s % 3600) / 60 << 'm';
      else if (s >= 60)
        out << s / 60 << 'm' << std::setw(2) << std::setfill('0') << s % 60
            << 's';
      else
        out << s << 's';
      return out.str();
    }

    std::string
    residual_list(const std::vector<double> &residuals)
    {
      std::ostringstream out;
      out << " |R|:";
      for (const double r : residuals)
        out << ' ' << std::scientific << std::setprecision(1) << r;
      return out.str();
    }
  } // namespace

  namespace
  {
    // The files a run writes into Output/Directory.
    bool
    is_result_file(const std::string &name)
    {
      const auto starts = [&](const char *prefix) {
        return name.rfind(prefix, 0) == 0;
      };
      return name == "statistics.csv" || name == "statistics_columns.csv" ||
             name == "solution.pvd" ||
             (starts("solution-") && name.size() > 4 &&
              (name.substr(name.size() - 4) == ".vtu" ||
               name.substr(name.size() - 5) == ".pvtu")) ||
             (starts("checkpoint-") && name.size() > 4 &&
              name.substr(name.size() - 4) == ".bin") ||
             name.find(".tmp.") != std::string::npos;
    }
  } // namespace

  Checkpoint
  Solid::checkpoint(const unsigned int step,
                    const unsigned int n_newton,
                    const StepControl &step_control) const
  {
    Checkpoint c;
    c.step                     = step;
    c.time                     = time;
    c.n_newton                 = n_newton;
    const StepControl::State s = step_control.state();
    c.step_size                = s.dt;
    c.step_level               = s.level;
    c.failures                 = s.failures;
    c.statistics_rows          = statistics.n_rows();
    for (unsigned int b = 0; b < solution.n_blocks(); ++b)
      c.solution.insert(c.solution.end(),
                        solution.block(b).begin(),
                        solution.block(b).end());
    for (const PointHistory *point : point_history.all_points())
      {
        c.point_values.insert(c.point_values.end(),
                              point->state.begin(),
                              point->state.end());
        c.point_values.push_back(point->active_stress);
      }
    if (vtu_output)
      c.pvd_records = vtu_output->records();
    if (circulation)
      {
        c.extra["circulation"]    = circulation->state();
        c.extra["energy_balance"] = energy_balance->totals();
      }
    return c;
  }

  void
  Solid::restore(const Checkpoint &c,
                 unsigned int     &step,
                 unsigned int     &n_newton,
                 StepControl      &step_control)
  {
    const auto &points   = point_history.all_points();
    std::size_t n_values = 0;
    for (const PointHistory *point : points)
      n_values += point->state.size() + 1;
    const auto n_owned = solution.locally_owned_size();
    const bool fits =
      c.solution.size() == n_owned && c.point_values.size() == n_values;
    AssertThrow(
      !Utilities::MPI::logical_or(!fits, discretisation.mpi_communicator),
      ExcMessage(
        "--resume: the checkpoint of step " + std::to_string(c.step) +
        " does not fit this scene (" + std::to_string(c.solution.size()) +
        " DoFs on this rank, this scene has " + std::to_string(n_owned) +
        "): resume with the scene, the settings and the number of "
        "MPI ranks that wrote it."));
    auto from = c.solution.begin();
    for (unsigned int b = 0; b < solution.n_blocks(); ++b)
      {
        std::copy(from,
                  from + solution.block(b).locally_owned_size(),
                  solution.block(b).begin());
        from += solution.block(b).locally_owned_size();
      }
    solution_changed();
    previous_step = 0;
    auto value    = c.point_values.begin();
    for (PointHistory *point : points)
      {
        for (double &x : point->state)
          x = *value++;
        point->active_stress = *value++;
      }
    time     = c.time;
    step     = c.step;
    n_newton = c.n_newton;
    step_control.set_state({c.step_size, c.step_level, c.failures});
    if (vtu_output)
      vtu_output->set_records(c.pvd_records);
    if (circulation)
      {
        AssertThrow(c.extra.count("circulation") == 1,
                    ExcMessage("--resume: the checkpoint of step " +
                               std::to_string(c.step) +
                               " has no circulation state: resume with the "
                               "scene that wrote it."));
        circulation->set_state(c.extra.at("circulation"));
        ghosted_solution = solution;
        energy_balance->restart(c.extra.count("energy_balance") ?
                                  c.extra.at("energy_balance") :
                                  std::vector<double>());
      }
  }

  void
  Solid::run(const bool resume)
  {
    const MPI_Comm     comm    = discretisation.mpi_communicator;
    const unsigned int rank    = Utilities::MPI::this_mpi_process(comm);
    const unsigned int n_ranks = Utilities::MPI::n_mpi_processes(comm);
    progress << "sarcomere: " << discretisation.description() << ", "
             << discretisation.triangulation.n_active_cells() << " cells, "
             << discretisation.dof_handler.n_dofs() << " DoFs, "
             << nonlinear_solver.get_linear_solver().description();
    if (n_ranks > 1)
      progress << ", " << n_ranks << " MPI ranks";
    progress << std::endl;
    const std::string &directory = scene.output.directory;
    if (rank == 0)
      std::filesystem::create_directories(directory);
    MPI_Barrier(comm);
    // Rank 0 holds the lock and writes the statistics and the records.
    std::unique_ptr<DirectoryLock> lock;
    if (rank == 0)
      lock = std::make_unique<DirectoryLock>(directory);
    const std::string statistics_file = directory + "/statistics.csv";
    const std::string suffix          = checkpoint_suffix(rank, n_ranks);

    Timer        wall_clock;
    StepControl  step_control(scene.time);
    unsigned int step     = 0;
    unsigned int n_newton = 0;
    if (resume)
      {
        // Every rank takes the newest step that all ranks wrote whole.
        Checkpoint  c;
        std::string problem;
        try
          {
            c = read_newest_checkpoint(directory, suffix);
            const unsigned int common = Utilities::MPI::min(c.step, comm);
            if (c.step != common)
              c = read_newest_checkpoint(directory, suffix, common);
          }
        catch (const std::exception &exc)
          {
            problem = error_message(exc);
          }
        AssertThrow(!Utilities::MPI::logical_or(!problem.empty(), comm),
                    ExcMessage(problem.empty() ?
                                 "--resume: another rank has no readable "
                                 "checkpoint." :
                                 problem));
        restore(c, step, n_newton, step_control);
        if (rank == 0)
          statistics.resume(statistics_file, c.statistics_rows);
        progress << "resuming at step " << step << ", t = " << time
                 << std::endl;
      }
    else
      {
        // The folder holds the results of one run: this one.
        if (rank == 0)
          for (const auto &entry :
               std::filesystem::directory_iterator(directory))
            if (is_result_file(entry.path().filename().string()))
              std::filesystem::remove(entry.path());
        MPI_Barrier(comm);
        // The initial state is the row of step 0.
        const std::vector<double> row = statistics_row(0, NewtonReport());
        if (rank == 0)
          {
            statistics.start(statistics_file);
            statistics.add_row(row);
          }
        if (vtu_output)
          vtu_output->write(0);
      }
    // The estimate of the time left is for a person at a terminal: output
    // to a file or a pipe (tests, scripts) does not depend on the machine.
    // mpirun gives every rank a pseudo-terminal wherever its own output
    // goes, so under mpirun there is no estimate.
    const bool show_time_left =
      isatty(STDOUT_FILENO) == 1 &&
      std::getenv("OMPI_COMM_WORLD_SIZE") == nullptr &&
      std::getenv("PMI_SIZE") == nullptr;
    Timer        loop_clock;
    const double loop_start = time;
    while (!step_control.finished(time))
      {
        const double       t_new  = step_control.next_time(time);
        const NewtonReport report = solve_time_step(t_new);
        if (!report.converged)
          {
            std::ostringstream last;
            last << "last residual " << std::scientific << std::setprecision(3)
                 << report.residuals.back();
            step_control.reject(t_new, last.str());
            progress << "  step to t = " << std::setprecision(8) << t_new
                     << " did not converge (" << residual_list(report.residuals)
                     << "): halving the step to " << std::defaultfloat
                     << std::setprecision(6) << step_control.step_size()
                     << std::endl;
            continue;
          }
        step_control.accept();
        ++step;
        n_newton += report.iterations;
        progress << "step " << std::setw(4) << step << "  t = " << std::setw(10)
                 << std::setprecision(6) << time << "  Newton " << std::setw(2)
                 << report.iterations << "  J " << report.jacobian_updates;
        if (nonlinear_solver.get_linear_solver().is_iterative())
          progress << "  linear " << report.linear_iterations;
        if (circulation)
          progress << "  phase "
                   << static_cast<unsigned int>(circulation->phase())
                   << std::fixed << std::setprecision(1) << "  p "
                   << circulation->pressure() / mmHg << " mmHg  V "
                   << circulation->volume() / mL << " mL";
        progress << ' ' << residual_list(report.residuals) << std::defaultfloat
                 << std::setprecision(6);
        if (show_time_left)
          progress << time_left(loop_clock.wall_time(),
                                time - loop_start,
                                scene.time.end_time - time);
        progress << std::endl;

        const std::vector<double> row = statistics_row(step, report);
        if (rank == 0)
          statistics.add_row(row);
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
            write_checkpoint(directory,
                             checkpoint(step, n_newton, step_control),
                             suffix);
            // A resumed run has no kept Jacobian and no extrapolation
            // history: dropping them here too makes the resumed run repeat
            // this one bit for bit.
            nonlinear_solver.forget_jacobian();
            previous_step = 0;
          }
      }

    pcout << "summary: " << step << " steps, " << n_newton
          << " Newton iterations" << std::endl;
    if (circulation)
      print_beat_summary();
    if (!scene.output.cavity_ids.empty())
      {
        const double volume = cavity_volume();
        pcout << "  cavity volume: " << std::setprecision(7) << volume
              << std::endl;
      }
    const auto positions = point_positions();
    for (unsigned int i = 0; i < positions.size(); ++i)
      pcout << "  point " << scene.output.points[i].first << ": "
            << std::setprecision(7) << positions[i][0] << ' ' << positions[i][1]
            << ' ' << positions[i][2] << std::endl;
    if (scene.output.print_timing)
      pcout << "  wall time " << std::setprecision(3) << wall_clock.wall_time()
            << " s" << std::endl;
  }
} // namespace sarcomere
