// What each quadrature point remembers: its material frame, what the
// active law knows of it, and the active law's state at the last accepted
// time, in deal.II's CellDataStorage. The state changes only when a step is
// accepted (commit); trial iterates never touch it.
#ifndef sarcomere_solver_point_history_h
#define sarcomere_solver_point_history_h

#include <deal.II/base/quadrature_point_data.h>

#include <sarcomere/active_laws/active_law.h>
#include <sarcomere/base/state.h>
#include <sarcomere/materials/passive_law.h>
#include <sarcomere/solver/discretisation.h>

#include <vector>

namespace sarcomere
{
  struct PointHistory
  {
    MaterialFrame       frame;
    ActivePoint         active;
    std::vector<double> state;             // the active law's, committed
    double              active_stress = 0; // sigma1D of the committed state
  };

  class QuadraturePointHistory
  {
  public:
    // Frames (fibres and sheets from the Fibres subsection, the normal
    // n0 = f0 x s0 completing an orthonormal basis), positions, Td and APD
    // (if the law uses them: nodal fields interpolated with the linear
    // element, or averaged over the cell) and the law's initial state, at
    // every quadrature point.
    void
    setup(const Scene &scene, const Discretisation &discretisation);

    // The points of a cell, without allocation (CellDataStorage::get_data
    // returns a new vector of shared pointers at every call).
    PointHistory *const *
    cell_points(
      const typename Triangulation<3>::active_cell_iterator &cell) const
    {
      return &points[cell->active_cell_index() * n_points_per_cell];
    }

    // Every point of the locally owned cells, cell by cell (only these
    // cells have points).
    const std::vector<PointHistory *> &
    all_points() const
    {
      return owned_points;
    }

    // The transmural coordinate d at the vertices of the prolate helix rule
    // (empty if the fibres and sheets do not use it), as setup() computed it.
    const std::vector<double> &
    transmural_coordinate() const
    {
      return transmural;
    }

    // The committed state and sigma1D of every point, under the name
    // "quadrature points".
    void
    save(StateMap &state) const;
    void
    load(const StateMap &state);

  private:
    CellDataStorage<typename Triangulation<3>::cell_iterator, PointHistory>
                                storage;
    std::vector<PointHistory *> points; // by active cell index, or null
    std::vector<PointHistory *> owned_points;
    unsigned int                n_points_per_cell = 0;
    std::vector<double>         transmural;
  };
} // namespace sarcomere

#endif
