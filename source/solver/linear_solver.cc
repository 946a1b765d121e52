#include <deal.II/base/mpi.h>
#include <deal.II/dofs/dof_tools.h>
#include <deal.II/lac/dynamic_sparsity_pattern.h>
#include <deal.II/lac/solver_control.h>
#include <deal.II/lac/solver_gmres.h>

#include <sarcomere/solver/linear_solver.h>
#include <sarcomere/utilities/stderr_capture.h>

#include <algorithm>
#include <cstdlib>
#include <iostream>
#include <map>

#include <Amesos.h>
#include <Amesos_Mumps.h>
#include <Epetra_LinearProblem.h>
#include <Epetra_MultiVector.h>
#include <Teuchos_ParameterList.hpp>
#include <dlfcn.h>

namespace sarcomere
{
  namespace
  {
    const char *
    package_name(const DirectSolverPackage package)
    {
      switch (package)
        {
          case DirectSolverPackage::mumps:
            return "MUMPS";
          case DirectSolverPackage::klu:
            return "KLU";
          default:
            return "UMFPACK";
        }
    }

    // The owned entries of the blocks of v in sequence are the owned
    // entries of one vector on all DoFs (the monolithic matrix's, or the
    // serial one on a single rank), and back.
    void
    flatten(const VectorType &v, double *out)
    {
      for (unsigned int k = 0; k < v.n_blocks(); ++k)
        out = std::copy(v.block(k).begin(), v.block(k).end(), out);
    }

    void
    unflatten(const double *in, VectorType &v)
    {
      for (unsigned int k = 0; k < v.n_blocks(); ++k)
        {
          const auto n = v.block(k).locally_owned_size();
          std::copy(in, in + n, v.block(k).begin());
          in += n;
        }
    }

    // Memory the direct solver cannot get does not come with a smaller time
    // step: the run stops at once, on every rank, with a message that says
    // so. (A failed linear solve is a failed step to the nonlinear solver,
    // which would retry with ever smaller steps.)
    [[noreturn]] void
    stop_out_of_memory(const MPI_Comm comm, const std::string &detail)
    {
      StderrCapture::stop();
      std::cerr << "sarcomere: error: out of memory in the direct solver ("
                << detail
                << "): the factorisation of the Jacobian needs more memory "
                   "than this machine can give. Use Linear solver/Type = "
                   "iterative, fewer MPI ranks per node, or a coarser mesh."
                << std::endl;
      if (dealii::Utilities::MPI::n_mpi_processes(comm) > 1)
        MPI_Abort(comm, 1);
      std::exit(1);
    }

    // MUMPS's errors of memory it could not allocate (-13) or was not
    // allowed or estimated enough of (INFOG(1), MUMPS users' guide), known
    // to every rank after a phase: rank 0 stops the run.
    void
    stop_if_mumps_out_of_memory(Amesos_BaseSolver &solver,
                                const MPI_Comm     comm,
                                const char        *phase)
    {
      auto *mumps = dynamic_cast<Amesos_Mumps *>(&solver);
      if (mumps == nullptr)
        return;
      const int  global = mumps->GetINFOG() ? mumps->GetINFOG()[0] : 0;
      const int  local  = mumps->GetINFO() ? mumps->GetINFO()[0] : 0;
      const int  code   = global < 0 ? global : local;
      const bool memory = code == -8 || code == -9 || code == -11 ||
                          code == -13 || code == -14 || code == -15 ||
                          code == -17 || code == -19 || code == -20;
      const int worst = dealii::Utilities::MPI::min(memory ? code : 0, comm);
      if (worst == 0)
        return;
      if (dealii::Utilities::MPI::this_mpi_process(comm) == 0)
        stop_out_of_memory(comm,
                           "MUMPS error " + std::to_string(worst) + " in the " +
                             phase);
      MPI_Barrier(comm); // until rank 0 ends every rank
      StderrCapture::stop();
      std::exit(1);
    }

    // An entry of the Jacobian into its place in the monolithic matrix.
    // Under MPI the Jacobian's sparsity has a few entries on a rank's rows
    // from the other rank's cells that the monolithic one lacks; they are
    // zero, and must be.
    void
    copy_entry(double *place, const double value)
    {
      if (place != nullptr)
        *place = value;
      else
        AssertThrow(value == 0,
                    ExcMessage("A nonzero entry of the Jacobian has no place "
                               "in the matrix of the direct solver."));
    }

    // OpenBLAS's worker threads wait for work by spinning. On a small
    // system (MUMPS's fronts too small to share) they only take the core
    // from the assembly's threads: default.prm (1,335 DoFs) runs 6 % faster
    // with one BLAS thread, lv_heartbeat.prm (5,055) the same
    // (doc/performance.md). So below 10,000 DoFs, or with several ranks on
    // the cores, the BLAS runs on one thread, unless OPENBLAS_NUM_THREADS
    // says otherwise. Another BLAS than OpenBLAS is left alone.
    void
    limit_blas_threads(const types::global_dof_index n_dofs,
                       const unsigned int            n_ranks)
    {
      if (std::getenv("OPENBLAS_NUM_THREADS") != nullptr ||
          (n_dofs >= 10000 && n_ranks == 1))
        return;
      using SetThreads = void (*)(int);
      if (auto set = reinterpret_cast<SetThreads>(
            dlsym(RTLD_DEFAULT, "openblas_set_num_threads")))
        set(1);
    }
  } // namespace

  LinearSolver::LinearSolver(const LinearSolverParameters &parameters,
                             const Discretisation         &discretisation,
                             TimerOutput                  &timer)
    : parameters(parameters)
    , discretisation(discretisation)
    , timer(timer)
  {}

  LinearSolver::~LinearSolver() = default;

  void
  LinearSolver::setup()
  {
    const auto n_dofs = discretisation.dof_handler.n_dofs();
    iterative         = parameters.type == LinearSolverType::iterative ||
                (parameters.type == LinearSolverType::automatic &&
                 n_dofs > parameters.direct_dof_limit);
    factorized = false;
    const unsigned int n_ranks =
      dealii::Utilities::MPI::n_mpi_processes(discretisation.mpi_communicator);
    AssertThrow(iterative ||
                  parameters.direct_package != DirectSolverPackage::umfpack ||
                  n_ranks == 1,
                ExcMessage("Linear solver/Direct solver = UMFPACK runs on one "
                           "MPI rank only; this run has " +
                           std::to_string(n_ranks) + ": choose MUMPS or KLU."));
    limit_blas_threads(n_dofs, n_ranks);
    if (!iterative)
      setup_monolithic();
  }

  std::string
  LinearSolver::description() const
  {
    if (!iterative)
      return std::string(package_name(parameters.direct_package)) + " (direct)";
    return discretisation.mixed() ?
             "FGMRES, block preconditioner: AMG / weighted pressure mass" :
             "FGMRES, AMG preconditioner";
  }

  // The block Jacobian is copied into one matrix for the direct solvers,
  // on the same sparsity (the blocks in sequence).
  void
  LinearSolver::setup_monolithic()
  {
    const Discretisation &d = discretisation;
    if (parameters.direct_package == DirectSolverPackage::umfpack)
      {
        DynamicSparsityPattern dsp(d.dof_handler.n_dofs());
        DoFTools::make_sparsity_pattern(d.dof_handler,
                                        dsp,
                                        d.zero_constraints,
                                        false);
        serial_pattern.copy_from(dsp);
        serial_matrix.reinit(serial_pattern);
        return;
      }
    TrilinosWrappers::SparsityPattern pattern(d.owned_dofs,
                                              d.owned_dofs,
                                              d.relevant_dofs,
                                              d.mpi_communicator);
    DoFTools::make_sparsity_pattern(d.dof_handler,
                                    pattern,
                                    d.zero_constraints,
                                    false,
                                    dealii::Utilities::MPI::this_mpi_process(
                                      d.mpi_communicator));
    pattern.compress();
    monolithic.reinit(pattern);
    mono_x.reinit(d.owned_dofs, d.mpi_communicator);
    mono_b.reinit(d.owned_dofs, d.mpi_communicator);
    problem = std::make_unique<Epetra_LinearProblem>();
    problem->SetOperator(
      const_cast<Epetra_CrsMatrix *>(&monolithic.trilinos_matrix()));
    problem->SetLHS(&mono_x.trilinos_vector());
    problem->SetRHS(&mono_b.trilinos_vector());
    Amesos            factory;
    const std::string name =
      parameters.direct_package == DirectSolverPackage::mumps ? "Amesos_Mumps" :
                                                                "Amesos_Klu";
    amesos.reset(factory.Create(name.c_str(), *problem));
    AssertThrow(amesos != nullptr,
                ExcMessage("Linear solver/Direct solver: " + name +
                           " is not available in this Trilinos."));
    symbolic_done = false;
    entry_places.clear();
  }

  void
  LinearSolver::factorize(const MatrixType                     &J,
                          const TrilinosWrappers::SparseMatrix &pressure_mass)
  {
    matrix     = &J;
    factorized = false;
    if (iterative)
      build_preconditioner(J, pressure_mass);
    else
      try
        {
          factorize_direct(J);
        }
      catch (const std::bad_alloc &)
        {
          stop_out_of_memory(discretisation.mpi_communicator,
                             std::string(
                               package_name(parameters.direct_package)) +
                               ": an allocation failed");
        }
    factorized = true;
  }

  double *
  LinearSolver::monolithic_entry(const types::global_dof_index row,
                                 const types::global_dof_index column)
  {
    Epetra_CrsMatrix &A =
      const_cast<Epetra_CrsMatrix &>(monolithic.trilinos_matrix());
    const int local_row    = A.LRID(static_cast<int>(row));
    const int local_column = A.LCID(static_cast<int>(column));
    int       n            = 0;
    double   *values       = nullptr;
    int      *columns      = nullptr;
    if (local_row < 0 || local_column < 0 ||
        A.ExtractMyRowView(local_row, n, values, columns) != 0)
      return nullptr;
    for (int k = 0; k < n; ++k)
      if (columns[k] == local_column)
        return &values[k];
    return nullptr;
  }

  void
  LinearSolver::factorize_direct(const MatrixType &J)
  {
    TimerOutput::Scope timer_section(timer,
                                     std::string("Factorise (") +
                                       package_name(parameters.direct_package) +
                                       ")");
    const bool         serial =
      parameters.direct_package == DirectSolverPackage::umfpack;
    // The entries of the blocks in the order of their rows, into the
    // monolithic matrix (or UMFPACK's). The sparsity never changes, so the
    // place of each entry in the monolithic matrix is found once.
    const bool              find_places = !serial && entry_places.empty();
    std::size_t             entry       = 0;
    types::global_dof_index row_offset  = 0;
    for (unsigned int b = 0; b < J.n_block_rows(); ++b)
      {
        types::global_dof_index column_offset = 0;
        for (unsigned int c = 0; c < J.n_block_cols(); ++c)
          {
            const Epetra_CrsMatrix &block = J.block(b, c).trilinos_matrix();
            for (int local_row = 0; local_row < block.NumMyRows(); ++local_row)
              {
                int     n;
                double *row_values;
                int    *row_columns;
                block.ExtractMyRowView(local_row, n, row_values, row_columns);
                if (!serial && !find_places)
                  {
                    for (int k = 0; k < n; ++k, ++entry)
                      copy_entry(entry_places[entry], row_values[k]);
                    continue;
                  }
                const types::global_dof_index row =
                  row_offset + block.GRID(local_row);
                for (int k = 0; k < n; ++k)
                  {
                    const types::global_dof_index column =
                      column_offset + block.ColMap().GID(row_columns[k]);
                    if (serial)
                      serial_matrix.set(row, column, row_values[k]);
                    else
                      {
                        double *place = monolithic_entry(row, column);
                        entry_places.push_back(place);
                        copy_entry(place, row_values[k]);
                      }
                  }
              }
            column_offset += J.block(b, c).n();
          }
        row_offset += J.block(b, 0).m();
      }
    if (serial)
      {
        umfpack.factorize(serial_matrix);
        return;
      }
    monolithic.compress(VectorOperation::insert);
    // The sparsity never changes: the symbolic factorisation (ordering and
    // analysis, on the first Jacobian's values) is done once.
    const MPI_Comm comm = discretisation.mpi_communicator;
    if (!symbolic_done)
      {
        // MUMPS rescales the rows and columns at every factorisation
        // (ICNTL(8) = 77), a quarter of its time on small systems. The
        // displacement block has one unit (N/m) in every entry and needs no
        // scaling; a pressure block (m^2, and 1/kappa m^3) keeps it.
        if (auto *mumps = dynamic_cast<Amesos_Mumps *>(amesos.get());
            mumps != nullptr && J.n_block_rows() == 1)
          mumps->SetICNTL(8, 0);
        const int status = amesos->SymbolicFactorization();
        stop_if_mumps_out_of_memory(*amesos, comm, "analysis");
        AssertThrow(status == 0,
                    ExcMessage("The symbolic factorisation of the Jacobian "
                               "failed."));
        symbolic_done = true;
      }
    const int status = amesos->NumericFactorization();
    stop_if_mumps_out_of_memory(*amesos, comm, "factorisation");
    AssertThrow(status == 0,
                ExcMessage(
                  std::string(package_name(parameters.direct_package)) +
                  ": the numerical factorisation of the Jacobian "
                  "failed (a singular Jacobian)."));
  }

  void
  LinearSolver::build_preconditioner(
    const MatrixType                     &J,
    const TrilinosWrappers::SparseMatrix &pressure_mass)
  {
    TimerOutput::Scope    timer_section(timer, "Build preconditioner (AMG)");
    const Discretisation &d                 = discretisation;
    const TrilinosWrappers::SparseMatrix &A = J.block(0, 0);
    // Near-null space of the displacement block: three translations and
    // three rotations about the centroid of the mesh.
    if (!rigid_body_modes)
      {
        std::map<types::global_dof_index, Point<3>> support_points;
        std::vector<bool> displacement(d.fe->n_components(), false);
        displacement[0] = displacement[1] = displacement[2] = true;
        DoFTools::map_dofs_to_support_points(*d.mapping,
                                             d.dof_handler,
                                             support_points,
                                             ComponentMask(displacement));
        Point<3> centre;
        for (const auto &vertex : d.triangulation.get_vertices())
          centre += vertex / double(d.triangulation.n_vertices());
        const Epetra_Map &map = A.trilinos_matrix().RowMap();
        rigid_body_modes      = std::make_unique<Epetra_MultiVector>(map, 6);
        for (unsigned int c = 0; c < 3; ++c)
          {
            std::vector<bool> mask(d.fe->n_components(), false);
            mask[c] = true;
            const IndexSet dofs_c =
              DoFTools::extract_dofs(d.dof_handler, ComponentMask(mask));
            for (const auto i : dofs_c)
              {
                const int lid = map.LID(static_cast<int>(i));
                Assert(lid >= 0, ExcInternalError());
                const Tensor<1, 3> x        = support_points.at(i) - centre;
                (*rigid_body_modes)[c][lid] = 1.;
                // Rotations e_k x x: component c of e_0 x x = (0, -x2, x1),
                // e_1 x x = (x2, 0, -x0), e_2 x x = (-x1, x0, 0).
                const double rotation[3][3] = {{0., -x[2], x[1]},
                                               {x[2], 0., -x[0]},
                                               {-x[1], x[0], 0.}};
                for (unsigned int k = 0; k < 3; ++k)
                  (*rigid_body_modes)[3 + k][lid] = rotation[k][c];
              }
          }
      }
    TrilinosWrappers::PreconditionAMG::AdditionalData data;
    data.elliptic              = true;
    data.higher_order_elements = d.fe->degree > 1;
    data.smoother_sweeps       = parameters.amg_smoother_sweeps;
    data.aggregation_threshold = parameters.amg_aggregation_threshold;
    Teuchos::ParameterList              list;
    std::unique_ptr<Epetra_MultiVector> unused;
    data.set_parameters(list, unused, A);
    // The displacement DoFs of a support point are numbered consecutively
    // (x, y, z): ML aggregates the nodes as blocks of three equations.
    list.set("PDE equations", 3);
    list.set("null space: type", "pre-computed");
    list.set("null space: dimension", rigid_body_modes->NumVectors());
    list.set("null space: vectors", rigid_body_modes->Values());
    amg.initialize(A, list);
    if (d.mixed())
      mass_preconditioner.initialize(pressure_mass);
  }

  // P^-1 [r_u; r_p]: y_p = S~^-1 r_p, then y_u = A~^-1 (r_u - G y_p).
  void
  LinearSolver::vmult_preconditioner(VectorType       &dst,
                                     const VectorType &src) const
  {
    if (!discretisation.mixed())
      {
        amg.vmult(dst.block(0), src.block(0));
        return;
      }
    mass_preconditioner.vmult(dst.block(1), src.block(1));
    dst.block(1) *= -1.;
    tmp.reinit(src.block(0), true);
    matrix->block(0, 1).vmult(tmp, dst.block(1));
    tmp.sadd(-1., 1., src.block(0));
    amg.vmult(dst.block(0), tmp);
  }

  unsigned int
  LinearSolver::solve(const VectorType &b,
                      VectorType       &x,
                      const double      kinsol_tolerance)
  {
    Assert(factorized, ExcInternalError());
    if (!iterative)
      {
        TimerOutput::Scope timer_section(
          timer,
          std::string("Solve (") + package_name(parameters.direct_package) +
            ")");
        if (parameters.direct_package == DirectSolverPackage::umfpack)
          {
            Vector<double> full(b.size());
            flatten(b, full.begin());
            umfpack.solve(full);
            unflatten(full.begin(), x);
            return 1;
          }
        flatten(b, mono_b.begin());
        const int status = amesos->Solve();
        stop_if_mumps_out_of_memory(*amesos,
                                    discretisation.mpi_communicator,
                                    "solve");
        AssertThrow(status == 0,
                    ExcMessage("The direct solve with the factorised "
                               "Jacobian failed."));
        unflatten(mono_x.begin(), x);
        return 1;
      }

    TimerOutput::Scope timer_section(timer, "Solve (FGMRES)");
    double             tolerance = parameters.relative_tolerance * b.l2_norm();
    if (parameters.inexact_newton)
      tolerance = std::max(tolerance, kinsol_tolerance);
    SolverControl            control(parameters.max_iterations, tolerance);
    SolverFGMRES<VectorType> fgmres(
      control, SolverFGMRES<VectorType>::AdditionalData(100));
    struct Preconditioner
    {
      const LinearSolver &solver;
      void
      vmult(VectorType &dst, const VectorType &src) const
      {
        solver.vmult_preconditioner(dst, src);
      }
    } preconditioner{*this};
    x = 0;
    fgmres.solve(*matrix, x, b, preconditioner);
    return control.last_step();
  }
} // namespace sarcomere
