// The residual R(u, p_cav; t) of the weak form and its Jacobian dR/du
// (doc/equations.md, eqs. 1.3, 3.2, 4.1-4.7), assembled cell by cell on
// all cores with WorkStream: the volume term of the passive and active
// stresses, then the boundary terms (boundary_terms.h); and the commit of
// the quadrature-point state.
#ifndef sarcomere_solver_assembler_h
#define sarcomere_solver_assembler_h

#include <deal.II/base/thread_local_storage.h>
#include <deal.II/base/timer.h>

#include <sarcomere/scene.h>
#include <sarcomere/solver/boundary_terms.h>
#include <sarcomere/solver/discretisation.h>
#include <sarcomere/solver/linear_algebra.h>
#include <sarcomere/solver/point_history.h>
#include <sarcomere/solver/step_info.h>
#include <sarcomere/solver/step_kinematics.h>

#include <memory>
#include <vector>

namespace sarcomere
{
  class Assembler
  {
  public:
    Assembler(const Scene            &scene,
              const Discretisation   &discretisation,
              QuadraturePointHistory &point_history,
              TimerOutput            &timer);

    // The step the next assemblies are for, and how its velocity and
    // inertia depend on u (step_kinematics.h); the vectors `kinematics`
    // points to must outlive the assemblies.
    void
    set_step(const StepInfo &step, const StepKinematics &kinematics);
    const StepInfo &
    step() const
    {
      return current_step;
    }

    // The number of cavities whose pressure is an unknown (0 without a
    // coupling), and their pressures p_k in the next assemblies.
    unsigned int
    n_coupled_cavities() const
    {
      return scene.coupling ? scene.cavities.size() : 0;
    }
    void
    set_cavity_pressures(const std::vector<double> &p)
    {
      cavity_pressures = p;
    }

    // R(u) and, if `matrix` is given, dR/du, with `constraints` applied by
    // distribute_local_to_global, on the locally owned cells; with
    // `pressure_mass` (and `matrix`) also the preconditioner's pressure
    // mass matrix weighted by 1/mu; with `lift_constraints` and no matrix,
    // the residual minus K times the inhomogeneities of `constraints` (from
    // the cell tangents). u may be owned or ghosted. A failing cell on any
    // rank (an inverted element, a failed local solve) throws StepFailure
    // on every rank.
    void
    assemble(const VectorType                &u,
             VectorType                      *residual,
             MatrixType                      *matrix,
             const AffineConstraints<double> &constraints,
             TrilinosWrappers::SparseMatrix  *pressure_mass    = nullptr,
             const bool                       lift_constraints = false);

    // V_k(u) of the coupled cavities at the last assembly, summed over the
    // ranks, and with the last Jacobian dV_k/du (owned entries, zero in the
    // constrained rows).
    const std::vector<double> &
    cavity_volumes() const
    {
      return volumes;
    }
    const std::vector<VectorType> &
    cavity_volume_gradients() const
    {
      return volume_gradients;
    }

    // The static part f of the residual R = M a* + f + w f_n (eq. D.4) at u
    // and the given cavity pressures, for the step of the last set_step():
    // that of the last residual assembly if it was at this state, else
    // assembled.
    const VectorType &
    static_forces(const VectorType &u, const std::vector<double> &pressures);

    // The mass matrix int rho N_i . N_j dV in the displacement block, with
    // `constraints`.
    void
    assemble_mass_matrix(MatrixType                      &mass,
                         const AffineConstraints<double> &constraints);

    // Accepts the step: the active law's trial state at u becomes the
    // committed state of every locally owned quadrature point.
    void
    commit(const VectorType &u);

  private:
    struct ScratchData;
    struct CopyData;
    struct NoScratch
    {};

    ScratchData &
    thread_scratch() const;

    // ghosted = u, sized on first use.
    void
    update_ghosted(const VectorType &u);

    void
    local_assemble(const typename DoFHandler<3>::active_cell_iterator &cell,
                   ScratchData                                        &scratch,
                   CopyData                                           &copy,
                   const VectorType                                   &u,
                   const bool                                          tangent,
                   const bool pressure_mass) const;
    void
    add_boundary_terms(const typename DoFHandler<3>::active_cell_iterator &cell,
                       ScratchData      &scratch,
                       CopyData         &copy,
                       const VectorType &u,
                       const bool        tangent) const;

    const Scene                               &scene;
    const Discretisation                      &discretisation;
    QuadraturePointHistory                    &point_history;
    const ActiveLaw                           &active_law;
    TimerOutput                               &timer;
    std::vector<double>                        cavity_pressures;
    std::vector<std::unique_ptr<BoundaryTerm>> boundary_terms;
    mutable Threads::ThreadLocalStorage<std::shared_ptr<ScratchData>>
                   scratch_storage;
    StepInfo       current_step;
    StepKinematics kinematics;
    // The static forces of the last residual assembly, at this u and these
    // cavity pressures (empty: none).
    VectorType              forces, forces_state;
    std::vector<double>     forces_pressures;
    bool                    forces_requested = false;
    VectorType              ghosted; // u with ghost entries
    std::vector<double>     volumes;
    std::vector<VectorType> volume_gradients;
  };
} // namespace sarcomere

#endif
