// Read-only access to the state of the solver for postprocessors and
// output: the scene, the discretisation, the solution, the quadrature-point
// history, the cavities' volumes and pressures and the last accepted time.
// Postprocessors never reach into the driver.
#ifndef sarcomere_postprocessing_solver_access_h
#define sarcomere_postprocessing_solver_access_h


#include <sarcomere/postprocessing/statistics.h>
#include <sarcomere/scene.h>
#include <sarcomere/solver/discretisation.h>
#include <sarcomere/solver/linear_algebra.h>
#include <sarcomere/solver/point_history.h>

namespace sarcomere
{
  class SolverAccess
  {
  public:
    SolverAccess(const Scene                  &scene,
                 const Discretisation         &discretisation,
                 const QuadraturePointHistory &point_history,
                 const VectorType             &solution,
                 const VectorType             &velocity,
                 const std::vector<double>    &cavity_volumes,
                 const std::vector<double>    &cavity_pressures,
                 const double                 &time)
      : scene_(scene)
      , discretisation_(discretisation)
      , point_history_(point_history)
      , solution_(solution)
      , velocity_(velocity)
      , cavity_volumes_(cavity_volumes)
      , cavity_pressures_(cavity_pressures)
      , time_(time)
    {}

    const Scene &
    scene() const
    {
      return scene_;
    }
    const Discretisation &
    discretisation() const
    {
      return discretisation_;
    }
    const QuadraturePointHistory &
    point_history() const
    {
      return point_history_;
    }
    // With the ghost entries of the locally owned cells.
    const VectorType &
    solution() const
    {
      return solution_;
    }
    // The velocity of the time scheme in the last accepted state, with the
    // ghost entries (the backward difference when quasi-static).
    const VectorType &
    velocity() const
    {
      return velocity_;
    }
    // V_k of every cavity of the scene, and p_k of the coupled ones
    // (empty without a coupling), in the last accepted state.
    const std::vector<double> &
    cavity_volumes() const
    {
      return cavity_volumes_;
    }
    const std::vector<double> &
    cavity_pressures() const
    {
      return cavity_pressures_;
    }
    // The last accepted time.
    double
    time() const
    {
      return time_;
    }

  private:
    const Scene                  &scene_;
    const Discretisation         &discretisation_;
    const QuadraturePointHistory &point_history_;
    const VectorType             &solution_;
    const VectorType             &velocity_;
    const std::vector<double>    &cavity_volumes_;
    const std::vector<double>    &cavity_pressures_;
    const double                 &time_;
  };

  // A postprocessor adds columns to statistics.csv (each declared with its
  // quantity and meaning), evaluated on the last accepted state; values()
  // is called on every MPI rank and returns the global values on every
  // rank.
  class Postprocessor
  {
  public:
    explicit Postprocessor(const SolverAccess &access)
      : access(access)
    {}
    virtual ~Postprocessor() = default;

    virtual std::vector<StatisticsColumn>
    columns() const = 0;

    virtual std::vector<double>
    values() const = 0;

  protected:
    const SolverAccess &access;
  };
} // namespace sarcomere

#endif
