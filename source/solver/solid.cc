#include <deal.II/base/mpi.h>

#include <sarcomere/solver/solid.h>
#include <sarcomere/solver/step_control.h>
#include <sarcomere/utilities/output_file.h>

#include <filesystem>
#include <iomanip>
#include <iostream>

namespace sarcomere
{
  Solid::Solid(const Scene &scene)
    : scene(scene)
    , pcout(std::cout, Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0)
    , timer(pcout,
            scene.output.print_timing ? TimerOutput::summary :
                                        TimerOutput::never,
            TimerOutput::wall_times)
    , discretisation(scene)
    , assembler(scene, discretisation, point_history, timer)
    , nonlinear_solver(scene, discretisation, assembler, timer)
    , access(scene, discretisation, point_history, ghosted_solution, time)
  {}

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
    nonlinear_solver.setup();

    if (scene.active_law_name != "none")
      postprocessors.push_back(
        std::make_unique<ActiveStressStatistics>(access));
    if (!scene.output.cavity_ids.empty())
      postprocessors.push_back(std::make_unique<CavityVolume>(access));
    tracked_points = std::make_unique<TrackedPoints>(access);
    statistics.set_columns(statistics_columns());
    if (scene.output.write_vtu)
      vtu_output = std::make_unique<VTUOutput>(access);
  }

  NewtonReport
  Solid::solve_time_step(const double t)
  {
    assembler.set_step(time, t);
    const NewtonReport report = nonlinear_solver.solve(solution, t);
    if (report.converged)
      {
        assembler.commit(solution);
        time             = t;
        ghosted_solution = solution;
      }
    return report;
  }

  void
  Solid::solution_changed()
  {
    ghosted_solution = solution;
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

  std::vector<std::string>
  Solid::statistics_columns() const
  {
    std::vector<std::string> columns = {"step",
                                        "time",
                                        "newton_iterations",
                                        "jacobian_updates",
                                        "linear_iterations",
                                        "initial_residual",
                                        "final_residual"};
    for (const auto &postprocessor : postprocessors)
      for (const std::string &column : postprocessor->columns())
        columns.push_back(column);
    for (const std::string &column : tracked_points->columns())
      columns.push_back(column);
    return columns;
  }

  std::vector<double>
  Solid::statistics_row(const unsigned int  step,
                        const NewtonReport &report) const
  {
    std::vector<double> row = {double(step),
                               time,
                               double(report.iterations),
                               double(report.jacobian_updates),
                               double(report.linear_iterations),
                               report.residuals.front(),
                               report.residuals.back()};
    for (const auto &postprocessor : postprocessors)
      for (const double value : postprocessor->values())
        row.push_back(value);
    for (const double value : tracked_points->values())
      row.push_back(value);
    return row;
  }

  namespace
  {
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
      return name == "statistics.csv" || name == "solution.pvd" ||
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
    auto value = c.point_values.begin();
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
  }

  void
  Solid::run(const bool resume)
  {
    const MPI_Comm     comm    = discretisation.mpi_communicator;
    const unsigned int rank    = Utilities::MPI::this_mpi_process(comm);
    const unsigned int n_ranks = Utilities::MPI::n_mpi_processes(comm);
    pcout << "sarcomere: " << discretisation.description() << ", "
          << discretisation.triangulation.n_active_cells() << " cells, "
          << discretisation.dof_handler.n_dofs() << " DoFs, "
          << nonlinear_solver.get_linear_solver().description();
    if (n_ranks > 1)
      pcout << ", " << n_ranks << " MPI ranks";
    pcout << std::endl;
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
        pcout << "resuming at step " << step << ", t = " << time << std::endl;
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
        if (rank == 0)
          statistics.start(statistics_file);
        if (vtu_output)
          vtu_output->write(0);
      }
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
            pcout << "  step to t = " << std::setprecision(8) << t_new
                  << " did not converge (" << residual_list(report.residuals)
                  << "): halving the step to " << std::defaultfloat
                  << std::setprecision(6) << step_control.step_size()
                  << std::endl;
            continue;
          }
        step_control.accept();
        ++step;
        n_newton += report.iterations;
        pcout << "step " << std::setw(4) << step << "  t = " << std::setw(10)
              << std::setprecision(6) << time << "  Newton " << std::setw(2)
              << report.iterations << "  J " << report.jacobian_updates;
        if (nonlinear_solver.get_linear_solver().is_iterative())
          pcout << "  linear " << report.linear_iterations;
        pcout << ' ' << residual_list(report.residuals) << std::defaultfloat
              << std::setprecision(6) << std::endl;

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
            // A resumed run has no kept Jacobian: dropping it here too makes
            // the resumed run repeat this one bit for bit.
            nonlinear_solver.forget_jacobian();
          }
      }

    pcout << "summary: " << step << " steps, " << n_newton
          << " Newton iterations" << std::endl;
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
