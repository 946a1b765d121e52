// The energy balance of a beat (doc/heartbeat.md, eq. H.8). With R = 0 at
// every step, the power of the active fibre stress equals what the cavity
// pressure does on the blood, plus the dashpot dissipation, plus the change
// of the stored (passive and spring) energy:
//   W_active = W_pressure + D_dashpot + Delta E_stored,
// each accumulated from t = 0 with the trapezoidal rule:
//   W_active   = -sum int (s_n + s_n+1)/2 (e1D_n+1 - e1D_n) dV   (work the
//                sarcomeres deliver: tension times shortening),
//   W_pressure = -sum_k sum (p_n + p_n+1)/2 (V_n+1 - V_n)  (stroke work of
//                every coupled cavity k),
//   D_dashpot  =  sum int c |(u_n+1 - u_n)[.N]|^2 / dt dA,
//   E_stored   =  int W(F) [+ U(J)] dV + int k/2 |u[.N]|^2 dA.
// Over a periodic beat Delta E_stored = 0; the balance residual of the
// columns is the time-discretisation error.
#ifndef sarcomere_postprocessing_energy_balance_h
#define sarcomere_postprocessing_energy_balance_h

#include <sarcomere/base/state.h>
#include <sarcomere/postprocessing/solver_access.h>

namespace sarcomere
{
  class EnergyBalance : public Postprocessor
  {
  public:
    explicit EnergyBalance(const SolverAccess &access);

    std::vector<StatisticsColumn>
    columns() const override
    {
      return {{"active_work",
               Quantity::energy,
               "work delivered by the active fibre stress since t = 0"},
              {"pressure_work",
               Quantity::energy,
               "work of the cavity pressure on the blood since t = 0 "
               "(-int p dV: the stroke work)"},
              {"dashpot_dissipation",
               Quantity::energy,
               "energy dissipated by the spring-dashpot supports since "
               "t = 0"},
              {"stored_energy",
               Quantity::energy,
               "passive strain energy plus the energy of the support "
               "springs"}};
    }

    // Accumulates the step from the previous call to the accepted state.
    std::vector<double>
    values() const override;

    // The accepted state becomes the start of the next increment (at
    // set-up and after a restart), with the totals so far.
    void
    restart(const std::vector<double> &totals = {0, 0, 0});

    // The totals, under the name "energy balance".
    void
    save(StateMap &state) const;
    void
    load(const StateMap &state);

  private:
    // The previous accepted state.
    mutable double              previous_time = 0;
    mutable std::vector<double> previous_pressures, previous_volumes;
    mutable std::vector<double> previous_strain, previous_stress;
    mutable VectorType          previous_solution;
    mutable double active_work = 0, pressure_work = 0, dissipation = 0;

    // Loops over the owned cells: the stored energy, and with `accumulate`
    // the active work and dissipation of the increment (added to the
    // arguments) and the new previous state.
    double
    evaluate(const bool accumulate, double &work, double &dissipated) const;
  };
} // namespace sarcomere

#endif
