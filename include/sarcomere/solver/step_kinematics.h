// How the rates of a step depend on its unknown displacement u = u_n+1
// (doc/elastodynamics.md, eqs. D.2-D.6): every scheme of Time
// integration/Scheme makes the velocity and the inertia affine in u,
//   v(u) = c_v u + v~,   a*(u) = c_a u + a~,
// and the residual of the step is
//   R(u) = M a*(u) + f(u, v(u); t_n+1) + w f_n,
// with f the static part (stresses, loads, supports) and f_n its value at
// the accepted state (the generalised-alpha scheme interpolates the forces
// between t_n and t_n+1). The offsets are vectors with ghost entries, owned
// by the time integrator.
#ifndef sarcomere_solver_step_kinematics_h
#define sarcomere_solver_step_kinematics_h

#include <sarcomere/solver/linear_algebra.h>

namespace sarcomere
{
  struct StepKinematics
  {
    double            velocity_coefficient = 0;       // c_v = dv/du
    const VectorType *velocity_offset      = nullptr; // v~; null: v = 0
    double            inertia_coefficient  = 0;       // c_a = da*/du
    const VectorType *inertia_offset       = nullptr; // a~; null: no inertia
    double            history_weight       = 0;       // w
    const VectorType *history_force        = nullptr; // f_n (owned entries)

    bool
    has_inertia() const
    {
      return inertia_offset != nullptr;
    }
  };
} // namespace sarcomere

#endif
