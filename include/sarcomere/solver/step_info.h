// The time step a solve is for (doc/equations.md, section 5): from the
// accepted time t_old to t_new. Laws, loads and couplings receive it as an
// argument and keep no clock of their own, so a scene is immutable once
// parsed and any number of solvers can share it.
#ifndef sarcomere_solver_step_info_h
#define sarcomere_solver_step_info_h

namespace sarcomere
{
  struct StepInfo
  {
    double t_old = 0;
    double t_new = 0;

    double
    dt() const
    {
      return t_new - t_old;
    }
  };
} // namespace sarcomere

#endif
