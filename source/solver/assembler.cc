#include <deal.II/base/work_stream.h>
#include <deal.II/fe/fe_values.h>
// distribute_local_to_global(vector, indices, vector, matrix) is not
// instantiated for Trilinos block vectors in the library.
#include <deal.II/lac/affine_constraints.templates.h>

#include <sarcomere/base/step_failure.h>
#include <sarcomere/materials/stress_response.h>
#include <sarcomere/materials/viscous_stress.h>
#include <sarcomere/solver/assembler.h>
#include <sarcomere/solver/cell_tangent.h>
#include <sarcomere/utilities/input.h>

#include <algorithm>
#include <limits>

namespace sarcomere
{
  // Per-thread shape data and work arrays, allocated once per thread.
  struct Assembler::ScratchData
  {
    ScratchData(const Mapping<3>       &mapping,
                const FiniteElement<3> &fe,
                const Quadrature<3>    &quadrature,
                const Quadrature<2>    &face_quadrature)
      : fe_values(mapping,
                  fe,
                  quadrature,
                  update_values | update_gradients | update_JxW_values |
                    update_quadrature_points)
      , fe_face_values(mapping,
                       fe,
                       face_quadrature,
                       update_values | update_gradients |
                         update_normal_vectors | update_JxW_values |
                         update_quadrature_points)
      , displacement_gradients(quadrature.size())
      , pressure_values(quadrature.size(), 0.)
      , displacements(quadrature.size())
      , offset_values(quadrature.size())
      , offset_gradients(quadrature.size())
      , face_displacement_gradients(face_quadrature.size())
      , face_displacements(face_quadrature.size())
      , face_velocities(face_quadrature.size())
      , cell_tangent(fe)
    {}
    ScratchData(const ScratchData &other)
      : ScratchData(other.fe_values.get_mapping(),
                    other.fe_values.get_fe(),
                    other.fe_values.get_quadrature(),
                    other.fe_face_values.get_quadrature())
    {}

    FEValues<3>               fe_values;
    FEFaceValues<3>           fe_face_values;
    std::vector<Tensor<2, 3>> displacement_gradients;
    std::vector<double>       pressure_values;
    std::vector<Tensor<1, 3>> displacements;    // u
    std::vector<Tensor<1, 3>> offset_values;    // a~ (step_kinematics.h)
    std::vector<Tensor<2, 3>> offset_gradients; // Grad v~
    std::vector<Tensor<2, 3>> face_displacement_gradients;
    std::vector<Tensor<1, 3>> face_displacements; // u
    std::vector<Tensor<1, 3>> face_velocities;    // v = c_v u + v~
    CellTangent               cell_tangent;       // also the component table
    StressResponse            response;
  };

  struct Assembler::CopyData
  {
    std::string                          failure; // empty: the cell succeeded
    bool                                 recoverable = true;
    CellTerms                            terms;   // residual, matrix, cavities
    Vector<double>                       inertia; // int rho a* . N_i dV
    Vector<double>                       forces;  // the residual less it
    FullMatrix<double>                   cell_pressure_mass; // int N_i N_j / mu
    std::vector<types::global_dof_index> dof_indices;
  };

  Assembler::Assembler(const Scene            &scene,
                       const Discretisation   &discretisation,
                       QuadraturePointHistory &point_history,
                       TimerOutput            &timer)
    : scene(scene)
    , discretisation(discretisation)
    , point_history(point_history)
    , active_law(*scene.active_law)
    , timer(timer)
    , cavity_pressures(scene.cavities.size(), 0.)
    , boundary_terms(make_boundary_terms(scene, cavity_pressures))
    , volumes(n_coupled_cavities(), 0.)
    , volume_gradients(n_coupled_cavities())
  {}

  void
  Assembler::set_step(const StepInfo &step, const StepKinematics &k)
  {
    current_step = step;
    kinematics   = k;
    forces.reinit(0);
  }

  // Residual and tangent of one cell (eqs. 1.3, 4.1 and D.4):
  //   R_i = int rho a* . N_i dV + int P : grad N_i dV
  //         [+ int (J - 1) N^p_i dV] + boundary terms,
  // with P = F (S_passive + S_active + S_viscous) and its derivative from
  // the quadrature-point kernels; copy.forces holds R less the inertia.
  void
  Assembler::local_assemble(
    const typename DoFHandler<3>::active_cell_iterator &cell,
    ScratchData                                        &scratch,
    CopyData                                           &copy,
    const VectorType                                   &u,
    const bool                                          tangent,
    const bool                                          pressure_mass) const
  {
    const FiniteElement<3> &fe            = *discretisation.fe;
    const unsigned int      dofs_per_cell = fe.n_dofs_per_cell();
    const auto             &component     = scratch.cell_tangent.components();
    CellTerms              &terms         = copy.terms;
    terms.residual.reinit(dofs_per_cell);
    if (tangent)
      terms.matrix.reinit(dofs_per_cell, dofs_per_cell);
    terms.cavity_volumes.assign(n_coupled_cavities(), 0.);
    terms.cavity_gradients.resize(n_coupled_cavities());
    for (Vector<double> &gradient : terms.cavity_gradients)
      gradient.reinit(0);
    if (pressure_mass)
      copy.cell_pressure_mass.reinit(dofs_per_cell, dofs_per_cell);
    copy.dof_indices.resize(dofs_per_cell);
    cell->get_dof_indices(copy.dof_indices);

    const FEValuesExtractors::Vector displacement(first_u_component);
    const FEValuesExtractors::Scalar pressure_field(p_component);

    FEValues<3> &fe_values = scratch.fe_values;
    fe_values.reinit(cell);
    fe_values[displacement].get_function_gradients(
      u, scratch.displacement_gradients);
    if (discretisation.mixed())
      fe_values[pressure_field].get_function_values(u, scratch.pressure_values);
    const double eta     = scene.materials.viscosity;
    const double rho     = scene.materials.density;
    const double c_v     = kinematics.velocity_coefficient;
    const bool   viscous = eta > 0 && kinematics.velocity_offset != nullptr;
    const bool   inertia = kinematics.has_inertia();
    if (viscous)
      fe_values[displacement].get_function_gradients(
        *kinematics.velocity_offset, scratch.offset_gradients);
    if (inertia)
      {
        fe_values[displacement].get_function_values(u, scratch.displacements);
        fe_values[displacement].get_function_values(*kinematics.inertia_offset,
                                                    scratch.offset_values);
        copy.inertia.reinit(dofs_per_cell);
      }

    PointHistory *const *points   = point_history.cell_points(cell);
    StressResponse      &response = scratch.response;
    for (unsigned int q = 0; q < fe_values.n_quadrature_points; ++q)
      {
        const PointHistory &point = *points[q];
        const Tensor<2, 3>  F =
          unit_symmetric_tensor<3>() + scratch.displacement_gradients[q];
        const Tensor<1, 3> &fibre = point.frame.fibre;
        passive_response(scene.materials,
                         F,
                         scratch.pressure_values[q],
                         point.frame,
                         tangent,
                         response);
        // At no step (the initial forces of a dynamic start) the committed
        // stress.
        const ActiveStress active = current_step.dt() > 0 ?
                                      active_law.stress(point.active,
                                                        point.state,
                                                        fibre_strain(F, fibre),
                                                        current_step,
                                                        nullptr) :
                                      ActiveStress{point.active_stress, 0.};
        add_active_fibre_stress(
          F, fibre, active.stress, active.dstress_dstrain, tangent, response);
        if (viscous)
          add_viscous_stress(F,
                             c_v * scratch.displacement_gradients[q] +
                               scratch.offset_gradients[q],
                             c_v,
                             eta,
                             tangent,
                             response);

        const double JxW = fe_values.JxW(q);
        // The inertia rho a* = rho (c_a u + a~) and its tangent rho c_a M.
        if (inertia)
          {
            const Tensor<1, 3> a =
              kinematics.inertia_coefficient * scratch.displacements[q] +
              scratch.offset_values[q];
            const double mass = rho * kinematics.inertia_coefficient * JxW;
            for (unsigned int i = 0; i < dofs_per_cell; ++i)
              {
                const unsigned int c_i = component[i];
                if (!is_displacement(c_i))
                  continue;
                const double N_i = fe_values.shape_value(i, q);
                copy.inertia(i) += rho * a[c_i] * N_i * JxW;
                if (tangent)
                  for (unsigned int j = 0; j < dofs_per_cell; ++j)
                    if (component[j] == c_i)
                      terms.matrix(i, j) +=
                        mass * N_i * fe_values.shape_value(j, q);
              }
          }
        for (unsigned int i = 0; i < dofs_per_cell; ++i)
          {
            const unsigned int c_i = component[i];
            if (is_displacement(c_i))
              terms.residual(i) +=
                (response.P[c_i] * fe_values.shape_grad(i, q)) * JxW;
            else
              terms.residual(i) +=
                response.constraint * fe_values.shape_value(i, q) * JxW;
          }
        if (!tangent)
          continue;

        // The preconditioner's Schur complement -G^T A^-1 G ~ -M_p / mu
        // with the tangent shear stiffness mu = A_iJiJ / 9 (doc/solvers.md).
        if (pressure_mass)
          {
            double mu = 0;
            for (unsigned int i = 0; i < 3; ++i)
              for (unsigned int J = 0; J < 3; ++J)
                mu += response.A[i][J][i][J] / 9.;
            const double weight =
              JxW / std::max(std::abs(mu), std::numeric_limits<double>::min());
            for (unsigned int i = 0; i < dofs_per_cell; ++i)
              if (component[i] == p_component)
                for (unsigned int j = 0; j < dofs_per_cell; ++j)
                  if (component[j] == p_component)
                    copy.cell_pressure_mass(i, j) +=
                      fe_values.shape_value(i, q) *
                      fe_values.shape_value(j, q) * weight;
          }

        scratch.cell_tangent.add(fe_values, q, response, JxW, terms.matrix);
      }
    if (tangent)
      scratch.cell_tangent.finish(terms.matrix);
    if (cell->at_boundary())
      add_boundary_terms(cell, scratch, copy, u, tangent);
    // R = inertia + forces.
    if (inertia || forces_requested)
      copy.forces = terms.residual;
    if (inertia)
      terms.residual += copy.inertia;
  }

  // Every boundary term on every boundary face it acts on.
  void
  Assembler::add_boundary_terms(
    const typename DoFHandler<3>::active_cell_iterator &cell,
    ScratchData                                        &scratch,
    CopyData                                           &copy,
    const VectorType                                   &u,
    const bool                                          tangent) const
  {
    const FEValuesExtractors::Vector displacement(first_u_component);
    for (const unsigned int f : cell->face_indices())
      {
        if (!cell->face(f)->at_boundary())
          continue;
        const types::boundary_id id     = cell->face(f)->boundary_id();
        bool                     acting = false;
        for (const auto &term : boundary_terms)
          acting = acting || term->acts_on(id);
        if (!acting)
          continue;
        FEFaceValues<3> &fe_face_values = scratch.fe_face_values;
        fe_face_values.reinit(cell, f);
        fe_face_values[displacement].get_function_values(
          u, scratch.face_displacements);
        fe_face_values[displacement].get_function_gradients(
          u, scratch.face_displacement_gradients);
        const double c_v = kinematics.velocity_coefficient;
        if (kinematics.velocity_offset != nullptr)
          {
            fe_face_values[displacement].get_function_values(
              *kinematics.velocity_offset, scratch.face_velocities);
            for (unsigned int q = 0; q < scratch.face_velocities.size(); ++q)
              scratch.face_velocities[q] += c_v * scratch.face_displacements[q];
          }
        else
          std::fill(scratch.face_velocities.begin(),
                    scratch.face_velocities.end(),
                    Tensor<1, 3>());
        const FaceData face{fe_face_values,
                            scratch.face_displacements,
                            scratch.face_displacement_gradients,
                            scratch.face_velocities,
                            c_v,
                            scratch.cell_tangent.components(),
                            scratch.cell_tangent.displacement_dofs(),
                            scratch.cell_tangent.face_displacement_dofs(f),
                            current_step,
                            tangent};
        for (const auto &term : boundary_terms)
          if (term->acts_on(id))
            term->add(face, copy.terms);
      }
  }

  void
  Assembler::assemble(const VectorType                &u,
                      VectorType                      *residual,
                      MatrixType                      *matrix,
                      const AffineConstraints<double> &constraints,
                      TrilinosWrappers::SparseMatrix  *pressure_mass,
                      const bool                       lift_constraints)
  {
    TimerOutput::Scope timer_section(timer,
                                     matrix ? "Assemble Jacobian" :
                                              "Assemble residual");
    update_ghosted(u);
    VectorType  local_residual;
    VectorType &rhs = residual ? *residual : local_residual;
    discretisation.reinit_owned(rhs);
    if (matrix)
      *matrix = 0;
    if (pressure_mass)
      *pressure_mass = 0;

    const bool          tangent = matrix != nullptr || lift_constraints;
    const bool          mass    = matrix != nullptr && pressure_mass != nullptr;
    const unsigned int  k       = n_coupled_cavities();
    const bool          borders = matrix != nullptr && k > 0;
    std::vector<double> cavity_volume(k, 0.);
    if (borders)
      for (VectorType &gradient : volume_gradients)
        discretisation.reinit_owned(gradient);
    // The static forces f of the residual (eq. D.4) at u, kept for the
    // accepted state.
    const bool capture =
      (kinematics.has_inertia() || forces_requested) && !lift_constraints;
    VectorType captured;
    if (capture)
      discretisation.reinit_owned(captured);
    const auto  n_u = discretisation.dofs_per_block[0];
    std::string failure;
    bool        recoverable = true;
    WorkStream::run(
      discretisation.owned_cells(),
      [&](const typename DoFHandler<3>::active_cell_iterator &cell,
          NoScratch &,
          CopyData &copy) {
        // Exceptions do not leave WorkStream's worker threads: a failing
        // cell is reported through its copy data and rethrown below.
        copy.failure.clear();
        ScratchData &scratch = thread_scratch();
        try
          {
            local_assemble(cell, scratch, copy, ghosted, tangent, mass);
          }
        catch (const StepFailure &exc)
          {
            copy.failure     = exc.what();
            copy.recoverable = true;
          }
        catch (const std::exception &exc)
          {
            copy.failure     = error_message(exc);
            copy.recoverable = false;
          }
      },
      [&](const CopyData &copy) {
        if (!copy.failure.empty())
          {
            if (failure.empty() || (recoverable && !copy.recoverable))
              {
                failure     = copy.failure;
                recoverable = copy.recoverable;
              }
            return;
          }
        const CellTerms &terms = copy.terms;
        for (unsigned int c = 0; c < k; ++c)
          {
            cavity_volume[c] += terms.cavity_volumes[c];
            if (borders && terms.cavity_gradients[c].size() != 0)
              constraints.distribute_local_to_global(terms.cavity_gradients[c],
                                                     copy.dof_indices,
                                                     volume_gradients[c]);
          }
        if (capture)
          constraints.distribute_local_to_global(copy.forces,
                                                 copy.dof_indices,
                                                 captured);
        if (matrix)
          constraints.distribute_local_to_global(
            terms.matrix, terms.residual, copy.dof_indices, *matrix, rhs);
        else if (lift_constraints)
          constraints.distribute_local_to_global(terms.residual,
                                                 copy.dof_indices,
                                                 rhs,
                                                 terms.matrix);
        else
          constraints.distribute_local_to_global(terms.residual,
                                                 copy.dof_indices,
                                                 rhs);
        if (mass)
          for (unsigned int i = 0; i < copy.dof_indices.size(); ++i)
            if (copy.dof_indices[i] >= n_u)
              for (unsigned int j = 0; j < copy.dof_indices.size(); ++j)
                if (copy.dof_indices[j] >= n_u)
                  pressure_mass->add(copy.dof_indices[i] - n_u,
                                     copy.dof_indices[j] - n_u,
                                     copy.cell_pressure_mass(i, j));
      },
      NoScratch(),
      CopyData());

    // Every rank learns of a failure anywhere (an inverted element on one
    // rank must not leave the others waiting in a collective call).
    const MPI_Comm comm   = discretisation.mpi_communicator;
    const bool     failed = Utilities::MPI::logical_or(!failure.empty(), comm);
    const bool     fatal =
      Utilities::MPI::logical_or(!failure.empty() && !recoverable, comm);
    rhs.compress(VectorOperation::add);
    if (kinematics.history_weight != 0)
      rhs.add(kinematics.history_weight, *kinematics.history_force);
    if (capture)
      {
        captured.compress(VectorOperation::add);
        if (!failed)
          {
            forces = captured;
            discretisation.reinit_owned(forces_state);
            forces_state     = u;
            forces_pressures = cavity_pressures;
          }
      }
    if (borders)
      for (VectorType &gradient : volume_gradients)
        gradient.compress(VectorOperation::add);
    for (unsigned int c = 0; c < k; ++c)
      volumes[c] = Utilities::MPI::sum(cavity_volume[c], comm);
    if (matrix)
      matrix->compress(VectorOperation::add);
    if (pressure_mass)
      pressure_mass->compress(VectorOperation::add);
    if (fatal)
      throw std::runtime_error(failure.empty() ?
                                 "the assembly failed on another MPI rank." :
                                 "the assembly failed: " + failure);
    if (failed)
      throw StepFailure(failure.empty() ? "a cell on another MPI rank failed." :
                                          failure);
  }

  // The shape data of this thread, computed on its first use and kept for
  // the life of the assembler (WorkStream would build new ones for every
  // assembly: for small meshes that cost more than the assembly).
  Assembler::ScratchData &
  Assembler::thread_scratch() const
  {
    std::shared_ptr<ScratchData> &scratch = scratch_storage.get();
    if (!scratch)
      scratch = std::make_shared<ScratchData>(*discretisation.mapping,
                                              *discretisation.fe,
                                              discretisation.quadrature,
                                              discretisation.face_quadrature);
    return *scratch;
  }

  const VectorType &
  Assembler::static_forces(const VectorType          &u,
                           const std::vector<double> &pressures)
  {
    const bool same =
      forces.size() == u.size() && pressures == forces_pressures &&
      !Utilities::MPI::logical_or(owned_values(u) != owned_values(forces_state),
                                  discretisation.mpi_communicator);
    if (!same)
      {
        const std::vector<double> kept = cavity_pressures;
        cavity_pressures               = pressures;
        VectorType unused;
        forces_requested = true;
        try
          {
            assemble(u, &unused, nullptr, discretisation.zero_constraints);
          }
        catch (...)
          {
            forces_requested = false;
            cavity_pressures = kept;
            throw;
          }
        forces_requested = false;
        cavity_pressures = kept;
      }
    return forces;
  }

  void
  Assembler::assemble_mass_matrix(MatrixType                      &mass,
                                  const AffineConstraints<double> &constraints)
  {
    const FiniteElement<3>              &fe = *discretisation.fe;
    FEValues<3>                          fe_values(*discretisation.mapping,
                          fe,
                          discretisation.quadrature,
                          update_values | update_JxW_values);
    const unsigned int                   n = fe.n_dofs_per_cell();
    FullMatrix<double>                   cell_mass(n, n);
    std::vector<types::global_dof_index> dof_indices(n);
    const double                         rho = scene.materials.density;
    mass                                     = 0;
    for (const auto &cell : discretisation.owned_cells())
      {
        fe_values.reinit(cell);
        cell_mass = 0;
        for (unsigned int q = 0; q < fe_values.n_quadrature_points; ++q)
          for (unsigned int i = 0; i < n; ++i)
            {
              const unsigned int c_i = fe.system_to_component_index(i).first;
              if (!is_displacement(c_i))
                continue;
              for (unsigned int j = 0; j < n; ++j)
                if (fe.system_to_component_index(j).first == c_i)
                  cell_mass(i, j) += rho * fe_values.shape_value(i, q) *
                                     fe_values.shape_value(j, q) *
                                     fe_values.JxW(q);
            }
        cell->get_dof_indices(dof_indices);
        constraints.distribute_local_to_global(cell_mass, dof_indices, mass);
      }
    mass.compress(VectorOperation::add);
  }

  // The values of u on the locally owned cells, ghost entries included.
  void
  Assembler::update_ghosted(const VectorType &u)
  {
    if (ghosted.size() != u.size() || !ghosted.has_ghost_elements())
      discretisation.reinit_ghosted(ghosted);
    ghosted = u;
  }

  void
  Assembler::commit(const VectorType &u)
  {
    update_ghosted(u);
    FEValues<3>               fe_values(*discretisation.mapping,
                          *discretisation.fe,
                          discretisation.quadrature,
                          update_gradients);
    std::vector<Tensor<2, 3>> grad_u(discretisation.quadrature.size());
    std::vector<double>       trial;
    for (const auto &cell : discretisation.owned_cells())
      {
        fe_values.reinit(cell);
        fe_values[FEValuesExtractors::Vector(first_u_component)]
          .get_function_gradients(ghosted, grad_u);
        PointHistory *const *points = point_history.cell_points(cell);
        for (unsigned int q = 0; q < grad_u.size(); ++q)
          {
            PointHistory      &point = *points[q];
            const Tensor<2, 3> F     = unit_symmetric_tensor<3>() + grad_u[q];
            trial                    = point.state;
            point.active_stress      = active_law
                                    .stress(point.active,
                                            point.state,
                                            fibre_strain(F, point.frame.fibre),
                                            current_step,
                                            &trial)
                                    .stress;
            point.state.swap(trial);
          }
      }
  }
} // namespace sarcomere
