// The BCS law at one quadrature point: the local problem of one implicit time
// step, condensed to a scalar equation in ec and solved by a bracketed
// Newton iteration. Equation labels refer to doc/bcs_time_discretisation.md.
#include <deal.II/base/exceptions.h>

#include <sarcomere/active_laws/bcs_law.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <sstream>
#include <string>

namespace sarcomere
{
  using namespace dealii;

  namespace
  {
    // Local tolerance: |R| <= relative_tolerance * (scale of the terms of R).
    constexpr double       relative_tolerance = 1e-13;
    constexpr unsigned int max_iterations     = 50;

    // phi_k(x) = \int_0^1 (1-s)^{k-1}/(k-1)! e^{-x s} ds for x >= 0, k=1,2,3,
    // and E = e^{-x}: phi_1 = (1 - E)/x, phi_2 = (1 - phi_1)/x,
    // phi_3 = (1/2 - phi_2)/x. Derivatives: phi_1' = phi_2 - phi_1,
    // phi_2' = 2 phi_3 - phi_2.
    struct PhiFunctions
    {
      double E, phi1, phi2, phi3;
    };

    PhiFunctions
    phi_functions(const double x)
    {
      PhiFunctions f;
      f.E = std::exp(-x);
      if (x < 1.)
        {
          // Series phi_3 = sum_j (-x)^j / (j+3)!, then the recurrence
          // phi_k = 1/k! - x phi_{k+1}, which is stable for x < 1.
          constexpr unsigned int n_terms      = 18;
          static const auto      coefficients = []() {
            std::array<double, n_terms> c{};
            double                      factorial = 6.; // 3!
            for (unsigned int j = 0; j < n_terms; ++j)
              {
                c[j] = 1. / factorial;
                factorial *= j + 4.;
              }
            return c;
          }();
          double s = coefficients[n_terms - 1];
          for (unsigned int j = n_terms - 1; j-- > 0;)
            s = coefficients[j] - x * s;
          f.phi3 = s;
          f.phi2 = 0.5 - x * f.phi3;
          f.phi1 = 1. - x * f.phi2;
        }
      else
        {
          f.phi1 = -std::expm1(-x) / x;
          f.phi2 = (1. - f.phi1) / x;
          f.phi3 = (0.5 - f.phi2) / x;
        }
      return f;
    }

    // psi_k(z) = \int_0^1 r^k/k! e^{-z r} dr, k = 0, 1, 2, for z >= 0, as
    // the weights of (MP5): E = e^{-z}, w0 = z psi_0 = 1 - E, w1 = z psi_1,
    // w2 = 2 z psi_2. For z >= 1 by the recurrence
    // psi_k = (psi_{k-1} - E/k!)/z (stable there), for z < 1 by the series
    // psi_k = sum_j (-z)^j / (j! k! (j + k + 1)).
    struct PsiFunctions
    {
      double E, w0, w1, w2;
    };

    PsiFunctions
    psi_functions(const double z)
    {
      PsiFunctions f;
      f.E  = std::exp(-z);
      f.w0 = -std::expm1(-z);
      if (z < 1.)
        {
          constexpr unsigned int n_terms      = 18;
          static const auto      coefficients = []() {
            std::array<std::array<double, n_terms>, 2> c{};
            double                                     factorial = 1.; // j!
            for (unsigned int j = 0; j < n_terms; ++j)
              {
                c[0][j] = 1. / (factorial * (j + 2.));
                c[1][j] = 1. / (2. * factorial * (j + 3.));
                factorial *= j + 1.;
              }
            return c;
          }();
          double psi1 = coefficients[0][n_terms - 1];
          double psi2 = coefficients[1][n_terms - 1];
          for (unsigned int j = n_terms - 1; j-- > 0;)
            {
              psi1 = coefficients[0][j] - z * psi1;
              psi2 = coefficients[1][j] - z * psi2;
            }
          f.w1 = z * psi1;
          f.w2 = 2. * z * psi2;
        }
      else
        {
          const double psi0 = f.w0 / z;
          const double psi1 = (psi0 - f.E) / z;
          const double psi2 = (psi1 - 0.5 * f.E) / z;
          f.w1              = z * psi1;
          f.w2              = 2. * z * psi2;
        }
      return f;
    }

    double
    sign(const double x)
    {
      return (x > 0.) ? 1. : ((x < 0.) ? -1. : 0.);
    }

    // What the step computes for a given mean contractile rate v: kc, tau_c
    // and sigma_1D at t_{n+1} (for the series element: the stress that the
    // Maxwell branch (MP5) predicts, to be matched with Es (e1D - ec)), and
    // the derivatives of tau_c and of that stress with respect to v (on the
    // branch s = d|v|/dv, s = 0 giving the mean of the one-sided ones) and of
    // the stress with respect to e1D at t_{n+1}.
    struct StepValues
    {
      double stiffness;
      double tension;
      double dtension_dv;
      double stress;
      double dstress_dv;
      double dstress_de;
      // Derivative with respect to the trial stress Es (e1D - ec) that
      // fixes the end-point contractile rate (MP4); 0 for backward Euler.
      double dstress_dtrial = 0.;
    };

    // kc and tau_c with their derivatives d/dv during the walk over the
    // pieces of a step.
    struct KineticsState
    {
      double kc, dkc, tau, dtau;
    };

    // (MP1)-(MP2) over one piece of constant u, length h: the exact solution
    // of (B1)-(B2) with the rate frozen at v (s = d|v|/dv), x = h b:
    //   kc_b  = kc_a E + phi1 h n0 k0 |u|+,
    //   tau_b = tau_a E + phi1 h n0 sigma0 |u|+
    //           + h v (kc_a E + (phi1 - phi2) h n0 k0 |u|+).
    // On a piece of one sign of a smooth command, with the means of |u| and
    // |u|_+, kc_b and (for kc v = 0) tau_b stay exact when alpha = 0
    // (doc/benchmark_loads.md, L3).
    KineticsState
    advance_kinetics(const BCSParameters  &prm,
                     const CommandSegment &segment,
                     const double          v,
                     const double          s,
                     const KineticsState  &a)
    {
      const double       h    = segment.length;
      const double       rate = segment.abs_u + prm.alpha * std::abs(v);
      const double       dx   = h * prm.alpha * s; // dx/dv
      const PhiFunctions f    = phi_functions(h * rate);
      const double       Sk   = h * prm.n0 * prm.k0 * segment.pos_u;
      const double       St   = h * prm.n0 * prm.sigma0 * segment.pos_u;
      const double       Q    = a.kc * f.E + (f.phi1 - f.phi2) * Sk;
      const double       dQ =
        a.dkc * f.E +
        (-a.kc * f.E + (2. * f.phi2 - f.phi1 - 2. * f.phi3) * Sk) * dx;
      KineticsState b;
      b.kc   = a.kc * f.E + f.phi1 * Sk;
      b.dkc  = a.dkc * f.E + (-a.kc * f.E + (f.phi2 - f.phi1) * Sk) * dx;
      b.tau  = a.tau * f.E + f.phi1 * St + h * v * Q;
      b.dtau = a.dtau * f.E + (-a.tau * f.E + (f.phi2 - f.phi1) * St) * dx +
               h * Q + h * v * dQ;
      return b;
    }

    // R(ec_{n+1}) = Es (e1D - ec_{n+1}) - sigma(v), (BE4)/(MP6), at
    // ec_n + delta, and its derivative dR/d ec on the branch s.
    struct ResidualValue
    {
      double     residual;
      double     dresidual;
      StepValues values;
    };

    // Everything of one step that does not depend on ec_{n+1}.
    class LocalProblem
    {
    public:
      LocalProblem(const BCSParameters &parameters,
                   const BCSTimeScheme  scheme,
                   const BCSState      &old,
                   const double         e1d_new,
                   const StepCommand   &command,
                   const double         dt)
        : prm(parameters)
        , scheme(scheme)
        , old(old)
        , e1d(e1d_new)
        , dt(dt)
        , command(command)
        , average(scheme == BCSTimeScheme::backward_euler ?
                    command.averages() :
                    ElectricalCommand{0., 0.})
        , old_stress(parameters.Es *
                     (old.fibre_strain - old.contractile_strain))
        , mean_strain_rate((e1d_new - old.fibre_strain) / dt)
      {
        if (scheme == BCSTimeScheme::midpoint)
          command.for_each_segment(
            [&](const CommandSegment &) { ++n_segments; });
        // (MP5): e1D interpolated through (t_{n-1}, t_n, t_{n+1}),
        // de1D/dt(t) = mean_strain_rate + curvature (2 (t - t_n) - dt),
        // or linearly (curvature = 0) without a previous step.
        if (scheme == BCSTimeScheme::midpoint && old.previous_time_step > 0.)
          {
            const double h = old.previous_time_step;
            const double previous_rate =
              (old.fibre_strain - old.previous_fibre_strain) / h;
            curvature     = (mean_strain_rate - previous_rate) / (dt + h);
            dcurvature_de = 1. / (dt * (dt + h));
          }
      }

      // de1D/dt at t_n + t (MP5), and its derivative w.r.t. e1D(t_{n+1}).
      double
      strain_rate(const double t) const
      {
        return mean_strain_rate + curvature * (2. * t - dt);
      }

      double
      dstrain_rate_de(const double t) const
      {
        return 1. / dt + dcurvature_de * (2. * t - dt);
      }

      bool
      kinetics_at_rest() const
      {
        return old.stiffness == 0. && old.tension == 0. && command.at_rest();
      }

      // kc, tau_c and the stress at t_{n+1} for the mean contractile rate v
      // (with a rigid series element v = de1D/dt is the mean fibre rate).
      StepValues
      values(const double v, const double s, const double trial_stress) const
      {
        StepValues r;
        if (scheme == BCSTimeScheme::backward_euler)
          {
            // (BE1): kc (1 + dt b) = kc_n + dt n0 k0 |u|+,
            // (BE2): tau (1 + dt b) = tau_n + dt kc v + dt n0 sigma0 |u|+,
            // b = |u| + alpha |v| with the averages (E1).
            const double D =
              1. + dt * (average.abs_u + prm.alpha * std::abs(v));
            const double stiffness_source =
              dt * prm.n0 * prm.k0 * average.pos_u;
            const double tension_source =
              dt * prm.n0 * prm.sigma0 * average.pos_u;
            r.stiffness = (old.stiffness + stiffness_source) / D;
            r.tension =
              (old.tension + tension_source + dt * r.stiffness * v) / D;
            // d/dv with dD/dv = dt alpha s, dkc/dv = -kc (dD/dv) / D.
            r.dtension_dv =
              dt * r.stiffness / D -
              s * dt * prm.alpha * (dt * v * r.stiffness / D + r.tension) / D;
            // (BE3): sigma = tau + mu v.
            r.stress     = r.tension + prm.mu * v;
            r.dstress_dv = r.dtension_dv + prm.mu;
            r.dstress_de = 0.;
            return r;
          }

        // (MP1)-(MP2) on each piece [a, b] of constant u (advance_kinetics),
        // and (MP5) for the Maxwell branch with z = h Es/mu:
        //   sigma_b = e^{-z} sigma_a + w0 f_b - w1 h f'_b
        //             + w2 (tau_a - tau_b + h dtau/dt_b),
        // f = tau + mu de1D/dt, dtau/dt_b from (B2) at b with the contractile
        // rate r_b of (MP4): linear in time with mean v and end value
        // w = (trial_stress - tau_{n+1})/mu.
        const bool    series = prm.series_element;
        KineticsState k{old.stiffness, 0., old.tension, 0.};
        double        w = 0., dw_dv = 0.; // end-point rate, d w/dv
        bool          w_known = false;
        if (series && n_segments > 1)
          {
            // tau_{n+1} is needed before the walk: a first pass.
            KineticsState end = k;
            command.for_each_segment([&](const CommandSegment &segment) {
              end = advance_kinetics(prm, segment, v, s, end);
            });
            w       = (trial_stress - end.tau) / prm.mu;
            dw_dv   = -end.dtau / prm.mu;
            w_known = true;
          }
        double sigma = old_stress, dsigma = 0., dsigma_dw = 0., dsigma_de = 0.;
        double t = 0.; // time since t_n
        command.for_each_segment([&](const CommandSegment &segment) {
          const double        h = segment.length;
          const KineticsState b = advance_kinetics(prm, segment, v, s, k);
          t += h;
          if (series)
            {
              if (!w_known) // one piece: tau_b = tau_{n+1}
                {
                  w       = (trial_stress - b.tau) / prm.mu;
                  dw_dv   = -b.dtau / prm.mu;
                  w_known = true;
                }
              // (MP4): dtau/dt at b from (B2) with the rate r_b.
              const double theta = 2. * t / dt - 1.;
              const double r_b   = v * (1. - theta) + w * theta;
              const double rate = segment.end_abs_u + prm.alpha * std::abs(r_b);
              const double taudot = -rate * b.tau + r_b * b.kc +
                                    prm.n0 * prm.sigma0 * segment.end_pos_u;
              const double dtaudot_dr = -prm.alpha * sign(r_b) * b.tau + b.kc;
              const double dtaudot_dv =
                -rate * b.dtau + r_b * b.dkc + dtaudot_dr * (1. - theta);
              const double       dtaudot_dw = dtaudot_dr * theta;
              const PsiFunctions p   = psi_functions(h * prm.Es / prm.mu);
              const double       f_b = b.tau + prm.mu * strain_rate(t);
              const double fdot_b = taudot + 2. * prm.mu * curvature; // f' at b
              sigma = p.E * sigma + p.w0 * f_b - p.w1 * h * fdot_b +
                      p.w2 * (k.tau - b.tau + h * taudot);
              dsigma = p.E * dsigma + p.w0 * b.dtau - p.w1 * h * dtaudot_dv +
                       p.w2 * (k.dtau - b.dtau + h * dtaudot_dv);
              dsigma_dw = p.E * dsigma_dw + (p.w2 - p.w1) * h * dtaudot_dw;
              dsigma_de = p.E * dsigma_de + p.w0 * prm.mu * dstrain_rate_de(t) -
                          p.w1 * h * 2. * prm.mu * dcurvature_de;
            }
          k = b;
        });
        const double kc = k.kc, tau = k.tau, dtau = k.dtau;
        r.stiffness   = kc;
        r.tension     = tau;
        r.dtension_dv = dtau;
        if (series)
          {
            r.stress         = sigma;
            r.dstress_dv     = dsigma + dsigma_dw * dw_dv;
            r.dstress_de     = dsigma_de;
            r.dstress_dtrial = dsigma_dw / prm.mu;
          }
        else
          {
            // (B4) at t_{n+1}: sigma = tau + mu de1D/dt(t_{n+1}) (MP5), with
            // de1D/dt(t_{n+1}) = v + curvature dt; the dependence on e1D
            // through v is in dstress_dv, the rest in dstress_de.
            r.stress     = tau + prm.mu * strain_rate(dt);
            r.dstress_dv = dtau + prm.mu;
            r.dstress_de = prm.mu * dt * dcurvature_de;
          }
        return r;
      }

      // (BE4)/(MP6): R = sigma_trial - sigma(v, sigma_trial) with the trial
      // stress sigma_trial = Es (e1D - ec_n - delta) and v = delta/dt.
      ResidualValue
      residual(const double delta, const double s) const
      {
        ResidualValue r;
        const double  trial = prm.Es * (e1d - old.contractile_strain - delta);
        r.values            = values(delta / dt, s, trial);
        r.residual          = trial - r.values.stress;
        r.dresidual =
          -prm.Es * (1. - r.values.dstress_dtrial) - r.values.dstress_dv / dt;
        return r;
      }

      // Magnitude of the terms of R, for the relative tolerance.
      double
      residual_scale(const ResidualValue &at_zero) const
      {
        return std::abs(prm.Es * (e1d - old.contractile_strain)) +
               std::abs(old_stress) + std::abs(old.tension) +
               std::abs(at_zero.values.tension) +
               std::abs(at_zero.values.stress);
      }

      const BCSParameters    &prm;
      const BCSTimeScheme     scheme;
      const BCSState         &old;
      const double            e1d;
      const double            dt;
      const StepCommand      &command;
      const ElectricalCommand average;          // (E1), backward Euler only
      const double            old_stress;       // Es (e1D_n - ec_n)
      const double            mean_strain_rate; // (e1D - e1D_n)/dt
      double                  curvature     = 0;
      double                  dcurvature_de = 0;
      unsigned int            n_segments    = 0; // pieces of constant u
    };

    BCSResponse
    solve(const BCSParameters &parameters,
          const LocalProblem  &problem,
          const BCSState      &old,
          const double         e1d_new,
          const double         dt)
    {
      BCSResponse response;
      response.state                       = old;
      response.state.fibre_strain          = e1d_new;
      response.state.previous_fibre_strain = old.fibre_strain;
      response.state.previous_time_step    = dt;

      if (!parameters.series_element)
        {
          // (B4): rigid series element, ec = e1D, the kinetics with the mean
          // rate v = (e1D - e1D_n)/dt. No local solve.
          const double     v                = (e1d_new - old.fibre_strain) / dt;
          const StepValues k                = problem.values(v, sign(v), 0.);
          response.stress                   = k.stress;
          response.dstress_dstrain          = k.dstress_dv / dt + k.dstress_de;
          response.state.stiffness          = k.stiffness;
          response.state.tension            = k.tension;
          response.state.contractile_strain = e1d_new;
          return response;
        }

      // Scalar equation R(ec) = 0 for ec = ec_n + delta. R is continuous
      // and decreasing, smooth except at delta = 0 (the kink of |dec/dt|):
      // the sign of R(ec_n) gives the branch (the sign of dec/dt), on which
      // a Newton iteration safeguarded by a bracket [lower, upper] is run.
      ResidualValue at_zero   = problem.residual(0., 0.);
      const double  scale     = problem.residual_scale(at_zero);
      const double  tolerance = relative_tolerance * scale;
      AssertThrow(std::isfinite(at_zero.residual) && std::isfinite(tolerance),
                  ExcBCSLocalSolveFailed(e1d_new, dt, at_zero.residual, 0));
      double        delta   = 0.;
      double        s       = 0.; // d|v|/dv at the current iterate
      ResidualValue current = at_zero;
      if (problem.kinetics_at_rest())
        {
          // kc = tau_c = 0 stay 0 whatever v: R is affine in delta, and
          // one Newton step from 0 is its root. The same result as the
          // iteration below, without its cost (points far from activity).
          if (at_zero.residual != 0.)
            {
              delta                     = -at_zero.residual / at_zero.dresidual;
              s                         = sign(delta);
              current                   = problem.residual(delta, s);
              response.local_iterations = 1;
            }
        }
      else if (!(std::abs(at_zero.residual) <= tolerance))
        {
          s            = sign(at_zero.residual); // branch: one-sided at 0
          current      = problem.residual(0., s);
          double lower = -std::numeric_limits<double>::infinity();
          double upper = std::numeric_limits<double>::infinity();
          (s > 0 ? lower : upper) = 0.;
          // Natural size of the increment (tau frozen), for bracket
          // expansion.
          const double reference_step =
            std::abs(at_zero.residual) / (parameters.Es + parameters.mu / dt);
          while (!(std::abs(current.residual) <= tolerance))
            {
              AssertThrow(response.local_iterations < max_iterations &&
                            std::isfinite(current.residual),
                          ExcBCSLocalSolveFailed(e1d_new,
                                                 dt,
                                                 std::abs(current.residual) /
                                                   scale,
                                                 response.local_iterations));

              const double dR   = current.dresidual;
              double       next = delta - current.residual / dR;
              if (!(dR < 0.) || !(next > lower && next < upper))
                {
                  // Newton left the bracket (or R' >= 0): bisect, or expand
                  // towards the side on which the root lies.
                  if (std::isfinite(lower) && std::isfinite(upper))
                    next = 0.5 * (lower + upper);
                  else if (current.residual > 0.)
                    next =
                      delta + 2. * std::max(std::abs(delta), reference_step);
                  else
                    next =
                      delta - 2. * std::max(std::abs(delta), reference_step);
                }
              const double step = next - delta;
              delta             = next;
              s                 = sign(delta);
              current           = problem.residual(delta, s);
              ++response.local_iterations;
              if (current.residual > 0.)
                lower = delta;
              else if (current.residual < 0.)
                upper = delta;
              // The increment is resolved to round-off: nothing left to
              // gain.
              if (std::abs(step) <= 4. *
                                      std::numeric_limits<double>::epsilon() *
                                      std::abs(delta) &&
                  std::abs(current.residual) <= 1e3 * tolerance)
                break;
            }
        }

      // Consistent tangent (T) by the implicit function theorem: with
      // R = sigma_trial - sigma(v, e1D, sigma_trial), sigma_trial =
      // Es (e1D - ec), g = d sigma/d sigma_trial, d ec/d e1D = -R_e/R_ec and
      // d sigma/d e1D = Es (sigma_v/dt + sigma_e)/(Es (1 - g) + sigma_v/dt),
      // free of cancellation when Es >> mu/dt.
      const StepValues &k    = current.values;
      const double      soft = k.dstress_dv / dt;
      response.stress =
        parameters.Es * (e1d_new - old.contractile_strain - delta);
      response.dstress_dstrain =
        parameters.Es * (soft + k.dstress_de) /
        (parameters.Es * (1. - k.dstress_dtrial) + soft);
      response.state.stiffness          = k.stiffness;
      response.state.tension            = k.tension;
      response.state.contractile_strain = old.contractile_strain + delta;
      return response;
    }
  } // namespace



  void
  BCSParameters::check() const
  {
    const auto require = [](const bool   condition,
                            const char  *name,
                            const char  *requirement,
                            const double value) {
      if (!condition)
        {
          std::ostringstream text;
          text << "BCS law: " << name << " must be " << requirement << " (got "
               << value << ")";
          AssertThrow(false, ExcMessage(text.str()));
        }
    };
    require(sigma0 >= 0 && std::isfinite(sigma0), "sigma0", ">= 0", sigma0);
    require(k0 >= 0 && std::isfinite(k0), "k0", ">= 0", k0);
    require(katp > 0 && std::isfinite(katp), "katp", "> 0", katp);
    require(krs > 0 && std::isfinite(krs), "krs", "> 0", krs);
    require(alpha >= 0 && std::isfinite(alpha), "alpha", ">= 0", alpha);
    require(n0 >= 0 && n0 <= 1, "n0", "in [0, 1]", n0);
    require(Es > 0 && std::isfinite(Es), "Es", "> 0", Es);
    // A rigid series element needs no viscosity: mu = 0 gives sigma_1D =
    // tau_c (B4), the benchmark's active stress (doc/benchmark_loads.md).
    if (series_element)
      require(mu > 0 && std::isfinite(mu), "mu", "> 0", mu);
    else
      require(mu >= 0 && std::isfinite(mu),
              "mu",
              ">= 0 with a rigid series element",
              mu);
  }



  BCSLaw::BCSLaw(const BCSParameters &parameters, const BCSTimeScheme scheme)
    : parameters(parameters)
    , scheme(scheme)
  {
    parameters.check();
  }



  const BCSParameters &
  BCSLaw::get_parameters() const
  {
    return parameters;
  }



  BCSState
  BCSLaw::initial_state(const double stiffness,
                        const double tension,
                        const double fibre_strain) const
  {
    // (I1): dec/dt = 0, so sigma_1D = Es (e1D - ec) = tau_c.
    BCSState state;
    state.stiffness             = stiffness;
    state.tension               = tension;
    state.fibre_strain          = fibre_strain;
    state.contractile_strain    = parameters.series_element ?
                                    fibre_strain - tension / parameters.Es :
                                    fibre_strain;
    state.previous_fibre_strain = fibre_strain;
    state.previous_time_step    = 0.;
    return state;
  }



  double
  BCSLaw::local_residual(const BCSState      &old,
                         const double         e1d_new,
                         const double         t_old,
                         const double         t_new,
                         const BCSActivation &activation,
                         const double         contractile_strain) const
  {
    AssertThrow(t_new > t_old,
                ExcMessage("BCS law: the time step must be > 0"));
    const StepCommand command(
      t_old, t_new, activation, parameters.katp, parameters.krs);
    const LocalProblem problem(
      parameters, scheme, old, e1d_new, command, t_new - t_old);
    return problem.residual(contractile_strain - old.contractile_strain, 0.)
      .residual;
  }



  double
  BCSLaw::local_residual(const BCSState          &old,
                         const double             e1d_new,
                         const ElectricalCommand &command,
                         const double             dt,
                         const double             contractile_strain) const
  {
    AssertThrow(dt > 0, ExcMessage("BCS law: the time step must be > 0"));
    const StepCommand  step_command(command, dt);
    const LocalProblem problem(
      parameters, scheme, old, e1d_new, step_command, dt);
    return problem.residual(contractile_strain - old.contractile_strain, 0.)
      .residual;
  }



  BCSResponse
  BCSLaw::update(const BCSState      &old,
                 const double         e1d_new,
                 const double         t_old,
                 const double         t_new,
                 const BCSActivation &activation) const
  {
    AssertThrow(t_new > t_old,
                ExcMessage("BCS law: the time step must be > 0"));
    const double      dt = t_new - t_old;
    const StepCommand command(
      t_old, t_new, activation, parameters.katp, parameters.krs);
    const LocalProblem problem(parameters, scheme, old, e1d_new, command, dt);
    return solve(parameters, problem, old, e1d_new, dt);
  }



  BCSResponse
  BCSLaw::update(const BCSState       &old,
                 const double          e1d_new,
                 const double          t_old,
                 const double          t_new,
                 const SigmoidCommand &smooth_command) const
  {
    AssertThrow(t_new > t_old,
                ExcMessage("BCS law: the time step must be > 0"));
    const double       dt = t_new - t_old;
    const StepCommand  command(t_old, t_new, smooth_command);
    const LocalProblem problem(parameters, scheme, old, e1d_new, command, dt);
    return solve(parameters, problem, old, e1d_new, dt);
  }



  BCSResponse
  BCSLaw::update(const BCSState          &old,
                 const double             e1d_new,
                 const ElectricalCommand &command,
                 const double             dt) const
  {
    AssertThrow(dt > 0, ExcMessage("BCS law: the time step must be > 0"));
    const StepCommand  step_command(command, dt);
    const LocalProblem problem(
      parameters, scheme, old, e1d_new, step_command, dt);
    return solve(parameters, problem, old, e1d_new, dt);
  }
} // namespace sarcomere
