// The energy balance of a beat (doc/heartbeat.md, eq. H.8, and
// doc/elastodynamics.md, eq. D.9). With R = 0 at every step, the power of
// the active fibre stress equals what the cavity pressure does on the
// blood, plus the dashpot and viscous dissipation, plus the change of the
// stored (passive and spring) and kinetic energies:
//   W_active = W_pressure + D_dashpot + D_viscous + Delta E_stored
//              + Delta E_kinetic,
// each accumulated from t = 0 with the trapezoidal rule:
//   W_active   = -sum int (s_n + s_n+1)/2 (e1D_n+1 - e1D_n) dV   (work the
//                sarcomeres deliver: tension times shortening),
//   W_pressure = -sum_k sum (p_n + p_n+1)/2 (V_n+1 - V_n)  (stroke work of
//                every coupled cavity k)
//              + sum int (t_n + t_n+1)/2 . (u_n+1 - u_n) dA  (the prescribed
//                follower pressure, t = p cof(F) N on its boundary ids),
//   D_dashpot  =  sum int c |(u_n+1 - u_n)[.N]|^2 / dt dA,
//   D_viscous  =  sum int (S_v,n + S_v,n+1)/2 : (E_n+1 - E_n) dV,
//   E_stored   =  int W(F) [+ U(J)] dV + int k/2 |u[.N]|^2 dA,
//   E_kinetic  =  int rho/2 |v|^2 dV.
// The viscous and kinetic columns appear only in scenes with viscosity or
// inertia.
// Over a periodic beat Delta E_stored = 0; the balance residual of the
// columns is the time-discretisation error.
#ifndef sarcomere_postprocessing_energy_balance_h
#define sarcomere_postprocessing_energy_balance_h

#include <sarcomere/base/state.h>
#include <sarcomere/postprocessing/solver_access.h>
#include <sarcomere/utilities/space_time_function.h>

#include <memory>

namespace sarcomere
{
  class EnergyBalance : public Postprocessor
  {
  public:
    explicit EnergyBalance(const SolverAccess &access);

    // With a coupling, inertia or viscosity.
    static bool
    applies_to(const Scene &scene);

    std::vector<StatisticsColumn>
    columns() const override
    {
      std::vector<StatisticsColumn> result = {
        {"active_work",
         Quantity::energy,
         "work delivered by the active fibre stress since t = 0"},
        {"pressure_work",
         Quantity::energy,
         "work of the cavity pressures and the prescribed follower "
         "pressure on the blood since t = 0 (-int p dV: the stroke "
         "work)"},
        {"dashpot_dissipation",
         Quantity::energy,
         "energy dissipated by the spring-dashpot supports since "
         "t = 0"},
        {"stored_energy",
         Quantity::energy,
         "passive strain energy plus the energy of the support "
         "springs"}};
      if (viscous)
        result.push_back({"viscous_dissipation",
                          Quantity::energy,
                          "energy dissipated by the viscous stress since t "
                          "= 0"});
      if (dynamic)
        result.push_back(
          {"kinetic_energy", Quantity::energy, "int rho/2 |v|^2 dV"});
      return result;
    }

    // Accumulates the step from the previous call to the accepted state.
    std::vector<double>
    values() const override;

    // The accepted state becomes the start of the next increment (at
    // set-up and after a restart), with the totals so far.
    void
    restart(const std::vector<double> &totals = {0, 0, 0, 0});

    // The totals, under the name "energy balance".
    void
    save(StateMap &state) const;
    void
    load(const StateMap &state);

  private:
    const bool viscous, dynamic;
    // The previous accepted state.
    mutable double                     previous_time = 0;
    mutable std::vector<double>        previous_pressures, previous_volumes;
    mutable std::vector<double>        previous_strain, previous_stress;
    mutable std::vector<Tensor<2, 3>>  previous_green, previous_viscous;
    mutable std::vector<Tensor<1, 3>>  previous_traction; // p cof(F) N
    std::unique_ptr<SpaceTimeFunction> pressure;          // Boundary conditions
    mutable VectorType                 previous_solution;
    mutable double active_work = 0, pressure_work = 0, dissipation = 0,
                   viscous_dissipation = 0;

    // What one pass over the owned cells finds (sums over this rank).
    struct Sums
    {
      double stored = 0, kinetic = 0;
      double work = 0, dissipated = 0, viscous = 0,
             pressure = 0; // of the increment
    };

    // Loops over the owned cells: the stored and kinetic energies, and with
    // `accumulate` the active work and dissipation of the increment; then
    // the state becomes the previous one.
    Sums
    evaluate(const bool accumulate) const;
  };
} // namespace sarcomere

#endif
