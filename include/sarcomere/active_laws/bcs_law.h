// The Bestel-Clement-Sorine (BCS) sarcomere law at one quadrature point and
// its implicit time discretisations. The model (B1)-(B4) and the command (C1)
// are stated in doc/bcs_time_discretisation.md §1, the step-averaged command
// (E1) in §2, the schemes (BE1)-(BE4) and (MP1)-(MP6) in §3-§5, the tangent
// (T) in §6 and the equilibrium initial state (I1) in §9.
#ifndef sarcomere_active_laws_bcs_law_h
#define sarcomere_active_laws_bcs_law_h

#include <deal.II/base/exceptions.h>

#include <sarcomere/active_laws/electrical_command.h>

namespace sarcomere
{
  /**
   * Parameters of the BCS law (seed names in comments); any consistent unit
   * system.
   */
  struct BCSParameters
  {
    double sigma0 = 1.25e5; // sigma0, maximal active tension
    double k0     = 1e5;    // maximal active stiffness
    double katp   = 35;     // ATP binding rate [1/s]
    double krs    = 20;     // release rate [1/s]
    double alpha  = 1.5;    // cross-bridge destruction by fast shortening
    double n0     = 1;      // fraction of recruitable cross-bridges, in [0,1]
    double Es     = 3e6;    // series-element modulus
    double mu     = 70;     // viscosity of the contractile branch
    bool   series_element = true; // false: rigid series element, ec = e1D

    /**
     * Throws ExcMessage naming the offending parameter, e.g.
     * "BCS law: mu must be > 0 (got -1)", if mu (>= 0 with a rigid series
     * element), Es, katp or krs is not > 0, sigma0, k0 or alpha is not
     * >= 0, or n0 is not in [0, 1].
     */
    void
    check() const;
  };

  enum class BCSTimeScheme
  {
    backward_euler, // (BE1)-(BE4): first order, L-stable, kc >= 0
    midpoint        // (MP1)-(MP6): second order in kc, tau_c and sigma_1D, also
                    // with switches of u inside the step; L-stable, kc >= 0
  };

  /**
   * Committed state at one quadrature point at the end of an accepted step.
   * The zero state (all members 0) is the rest state at e1D = 0; any other
   * initial state should come from BCSLaw::initial_state(). The caller
   * stores it opaquely: only BCSLaw reads or writes the members.
   */
  struct BCSState
  {
    double stiffness          = 0; // kc
    double tension            = 0; // tau_c
    double contractile_strain = 0; // ec
    double fibre_strain       = 0; // e1D at that time
    // e1D at the start of the step that ended here, and the length of that
    // step (0: no such step). The mid-point scheme interpolates e1D through
    // the last three times, (MP5).
    double previous_fibre_strain = 0;
    double previous_time_step    = 0;
  };

  struct BCSResponse
  {
    double       stress;          // sigma_1D at t_{n+1}
    double       dstress_dstrain; // consistent d sigma_1D / d e1D (condensed)
    BCSState     state;           // trial state at t_{n+1}
    unsigned int local_iterations = 0; // Newton iterations of the ec solve
  };

  /**
   * Thrown by BCSLaw::update() if the local solve for ec does not converge
   * (it never did in the tests: see doc/bcs_time_discretisation.md). The
   * caller should treat it like a failed global Newton step (cut dt).
   */
  DeclException4(ExcBCSLocalSolveFailed,
                 double,
                 double,
                 double,
                 unsigned int,
                 << "BCS law: the local Newton iteration for ec did not "
                    "converge (e1D = "
                 << arg1 << ", dt = " << arg2 << ", relative residual " << arg3
                 << " after " << arg4 << " iterations)");

  /**
   * The BCS law, (B1)-(B4) of doc/bcs_time_discretisation.md:
   *   dkc/dt  = -(|u| + alpha |dec/dt|) kc  + n0 k0 |u|_+            (B1)
   *   dtau/dt = -(|u| + alpha |dec/dt|) tau + kc dec/dt + n0 sigma0 |u|_+
   *                                                                  (B2)
   *   sigma_1D = Es (e1D - ec) = tau + mu dec/dt                     (B3)
   * (with series_element == false: ec = e1D and sigma_1D = tau + mu de1D/dt,
   * (B4)), discretised implicitly over one step. The object is immutable and
   * may be shared between threads.
   */
  class BCSLaw
  {
  public:
    BCSLaw(const BCSParameters &parameters, const BCSTimeScheme scheme);

    /**
     * The state with active stiffness kc = stiffness >= 0 and tension
     * tau_c = tension at fibre strain e1D = fibre_strain in which the
     * Hill-Maxwell element is in equilibrium (dec/dt = 0, sigma_1D = tau_c):
     * ec = e1D - tau_c/Es, or ec = e1D with a rigid series element, (I1).
     */
    BCSState
    initial_state(const double stiffness,
                  const double tension,
                  const double fibre_strain) const;

    /**
     * Advance from the committed state `old` at t_old to the trial fibre
     * strain e1d_new at t_new > t_old, with the command (C1) of the point's
     * activation; the switches of u inside [t_old, t_new] are treated
     * exactly (doc §2). Valid for all t (before Td: u = -krs), continuous in
     * Td, APD, t_old and t_new. Pure function: it modifies nothing, allocates
     * nothing and may be called any number of times per step (Newton
     * iterates, line-search probes). Throws ExcBCSLocalSolveFailed if the
     * local solve fails, ExcMessage if t_new <= t_old.
     */
    BCSResponse
    update(const BCSState      &old,
           const double         e1d_new,
           const double         t_old,
           const double         t_new,
           const BCSActivation &activation) const;

    /**
     * The same with the smooth command a(t) of the 2025 benchmark (L1 of
     * doc/benchmark_loads.md), split at its sign changes. With alpha = 0,
     * kc = 0 (k0 = 0) and the mid-point scheme, tau_c is the exact solution
     * of (B2) at t_new (L3).
     */
    BCSResponse
    update(const BCSState       &old,
           const double          e1d_new,
           const double          t_old,
           const double          t_new,
           const SigmoidCommand &command) const;

    /**
     * The same over a step of length dt > 0 with the command known only by
     * its averages over the step (E1): the whole step is one segment of
     * constant u = the averages. Equal to the update above for backward
     * Euler; for the mid-point scheme it loses the exact treatment of the
     * switches (kept for comparisons and tests).
     */
    BCSResponse
    update(const BCSState          &old,
           const double             e1d_new,
           const ElectricalCommand &command,
           const double             dt) const;

    /**
     * The residual R(ec) of the scalar equation that update() solves for
     * the contractile strain ec at t_{n+1} ((BE4) or (MP6), in stress
     * units; continuous and decreasing in ec). Only meaningful with a series
     * element; exposed for verification.
     */
    double
    local_residual(const BCSState      &old,
                   const double         e1d_new,
                   const double         t_old,
                   const double         t_new,
                   const BCSActivation &activation,
                   const double         contractile_strain) const;

    double
    local_residual(const BCSState          &old,
                   const double             e1d_new,
                   const ElectricalCommand &command,
                   const double             dt,
                   const double             contractile_strain) const;

    const BCSParameters &
    get_parameters() const;

  private:
    const BCSParameters parameters;
    const BCSTimeScheme scheme;
  };
} // namespace sarcomere

#endif
