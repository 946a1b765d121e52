// Boundary conditions: Dirichlet displacements on boundary ids, a follower
// pressure and spring-dashpot supports (doc/equations.md, section 4).
#ifndef sarcomere_boundary_conditions_boundary_conditions_h
#define sarcomere_boundary_conditions_boundary_conditions_h

#include <deal.II/base/function_parser.h>
#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/tensor.h>
#include <deal.II/fe/component_mask.h>
#include <deal.II/grid/tria.h>

#include <sarcomere/boundary_conditions/benchmark_pressure.h>
#include <sarcomere/utilities/space_time_function.h>

#include <algorithm>
#include <array>
#include <map>
#include <memory>
#include <set>
#include <string>
#include <vector>

namespace sarcomere
{
  using namespace dealii;

  struct BoundaryConditionParameters
  {
    // Boundary id -> which displacement components are prescribed.
    std::map<types::boundary_id, std::array<bool, 3>> dirichlet;
    std::string                  dirichlet_displacement; // u_D(x, y, z, t)
    std::set<types::boundary_id> pressure_ids;
    // Where p comes from: the expression p(x, y, z, t), a time series file
    // (time, value) or the 2025 benchmark's ODE (doc/benchmark_loads.md).
    enum class PressureSource
    {
      expression,
      time_series,
      benchmark_2025
    };
    PressureSource              pressure_source = PressureSource::expression;
    std::string                 pressure;      // p(x, y, z, t)
    std::string                 pressure_file; // resolved against the scene
    BenchmarkPressureParameters benchmark_pressure;
    // p(t) of a time series or of the benchmark, made by parse_parameters()
    // (nullptr for the expression).
    std::shared_ptr<const TimeFunction> pressure_time_function;
    // Spring-dashpot (Robin) supports (eq. 4.4): normal only, and in all
    // directions, with stiffness k [stress/length] and damping c
    // [stress time/length].
    std::set<types::boundary_id> robin_normal_ids;
    double                       robin_normal_stiffness;
    double                       robin_normal_damping;
    std::set<types::boundary_id> robin_ids;
    double                       robin_stiffness;
    double                       robin_damping;

    static void
    declare_parameters(ParameterHandler &prm);
    // Relative file names resolve against `directory` (the scene's folder);
    // a time series is read here.
    void
    parse_parameters(ParameterHandler &prm, const std::string &directory);

    // The follower pressure p(x, t) of the chosen source, for the boundary
    // term and the statistics.
    std::unique_ptr<SpaceTimeFunction>
    make_pressure() const;

    // Times at which check_against() evaluates the expressions (e.g.
    // sample_times() of the Time subsection); set by the scene. Empty: the
    // expressions are evaluated at t = 0 only.
    std::vector<double> check_times;

    // Sets check_times to sample_times(end_time, time_step) and checks that
    // a pressure time series covers [0, end_time]; the error names the
    // entry, the file and Time/End time.
    void
    set_run_time(const double end_time, const double time_step);

    // Every id named above must exist on the mesh, and the expressions must
    // be finite where they act, at every time of check_times: the Dirichlet
    // displacement (all components) at the vertices of each Dirichlet
    // boundary, the pressure at the vertices of the pressure
    // boundaries. The error names the entry (and the point and time).
    void
    check_against(const Triangulation<3> &triangulation) const;
  };

  // Follower pressure p on a face with reference normal N (eq. 4.1): the
  // traction -p J F^-T N dA follows the deformed surface. The residual term
  // at a face quadrature point is  p cof(F) N . du  with cof(F) = J F^-T,
  // and its linearisation
  //   d(cof F)_iI / dF_kK = J (F^-T_iI F^-T_kK - F^-T_iK F^-T_kI).
  struct FollowerPressureResponse
  {
    Tensor<1, 3> traction;     // p cof(F) N
    Tensor<3, 3> dtraction_dF; // d traction_i / dF_kK
  };

  FollowerPressureResponse
  follower_pressure(const double        pressure,
                    const Tensor<2, 3> &F,
                    const Tensor<1, 3> &normal,
                    const bool          tangent);
} // namespace sarcomere

#endif
