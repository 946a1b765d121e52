// The residual R(u; t) of the weak form and its Jacobian dR/du
// (doc/equations.md, eqs. 1.3, 3.2, 4.1-4.2), assembled cell by cell on all
// cores with WorkStream, and the commit of the quadrature-point state.
#ifndef sarcomere_solver_assembler_h
#define sarcomere_solver_assembler_h

#include <deal.II/base/function_parser.h>
#include <deal.II/base/timer.h>
#include <deal.II/lac/sparse_matrix.h>
#include <deal.II/lac/vector.h>

#include <sarcomere/scene.h>
#include <sarcomere/solver/discretisation.h>
#include <sarcomere/solver/point_history.h>

#include <memory>

namespace sarcomere
{
  class Assembler
  {
  public:
    Assembler(const Scene            &scene,
              const Discretisation   &discretisation,
              QuadraturePointHistory &point_history,
              TimerOutput            &timer);

    // The step from the accepted time t_old to t_new: sets the time of the
    // loads and of the active law once, before any parallel assembly.
    void
    set_step(const double t_old, const double t_new);

    // R(u; t_new) and, if `matrix` is given, dR/du, with `constraints`
    // applied by distribute_local_to_global. A failing cell (an inverted
    // element, a failed local solve) throws on the calling thread.
    void
    assemble(const Vector<double>            &u,
             Vector<double>                  *residual,
             SparseMatrix<double>            *matrix,
             const AffineConstraints<double> &constraints);

    // Accepts the step: the active law's trial state at u becomes the
    // committed state of every quadrature point.
    void
    commit(const Vector<double> &u);

  private:
    struct ScratchData;
    struct CopyData;

    void
    local_assemble(const typename DoFHandler<3>::active_cell_iterator &cell,
                   ScratchData                                        &scratch,
                   CopyData                                           &copy,
                   const Vector<double>                               &u,
                   const bool tangent) const;

    const Scene                       &scene;
    const Discretisation              &discretisation;
    QuadraturePointHistory            &point_history;
    ActiveLaw                         &active_law;
    TimerOutput                       &timer;
    std::unique_ptr<FunctionParser<3>> pressure;
  };
} // namespace sarcomere

#endif
