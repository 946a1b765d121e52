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

    double
    sign(const double x)
    {
      return (x > 0.) ? 1. : ((x < 0.) ? -1. : 0.);
    }

    // kc and tau_c at t_{n+1} as functions of the mean contractile rate
    // v = (ec_{n+1} - ec_n)/dt, and d tau_c/dv = dtension_dv + s dtension_ds,
    // where s = d|v|/dv (+-1; 0 at v = 0 gives the mean of the one-sided
    // derivatives).
    struct Kinetics
    {
      double stiffness;
      double tension;
      double dtension_dv;
      double dtension_ds;
    };

    // R(ec_{n+1}) of (BE4)/(MP4) at ec_n + delta, and its derivative
    // dR/d ec = dresidual + s dresidual_ds; dresidual_plus_Es is dresidual
    // + Es, computed without cancellation.
    struct ResidualValue
    {
      double   residual;
      double   dresidual;
      double   dresidual_plus_Es;
      double   dresidual_ds;
      Kinetics kinetics;

      double
      derivative(const double s) const
      {
        return dresidual + s * dresidual_ds;
      }

      double
      derivative_plus_Es(const double s) const
      {
        return dresidual_plus_Es + s * dresidual_ds;
      }
    };

    // Everything of one step that does not depend on ec_{n+1}.
    class LocalProblem
    {
    public:
      LocalProblem(const BCSParameters     &parameters,
                   const BCSTimeScheme      scheme,
                   const BCSState          &old,
                   const double             e1d_new,
                   const ElectricalCommand &command,
                   const double             dt)
        : prm(parameters)
        , scheme(scheme)
        , old(old)
        , e1d(e1d_new)
        , dt(dt)
        , abs_u(command.abs_u)
        , stiffness_source(dt * parameters.n0 * parameters.k0 * command.pos_u)
        , tension_source(dt * parameters.n0 * parameters.sigma0 * command.pos_u)
        , old_stress(parameters.Es *
                     (old.fibre_strain - old.contractile_strain))
      {
        if (scheme == BCSTimeScheme::midpoint && parameters.series_element)
          {
            // (MP3): exponential trapezoidal rule for mu dec/dt = Es(e1D-ec)
            // - tau, with z = dt Es / mu.
            const PhiFunctions psi      = phi_functions(dt * prm.Es / prm.mu);
            psi1_over_psi2              = psi.phi1 / psi.phi2;
            inverse_compliance          = prm.mu / (dt * psi.phi2);
            Es_minus_inverse_compliance = -prm.mu * psi.phi1 / (dt * psi.phi2);
          }
      }

      // (BE1)-(BE2) or (MP1)-(MP2).
      Kinetics
      kinetics(const double v) const
      {
        const double rate = abs_u + prm.alpha * std::abs(v); // |u|+a|dec/dt|
        Kinetics     k;
        if (scheme == BCSTimeScheme::backward_euler)
          {
            // (BE1): kc (1 + dt b) = kc_n + dt n0 k0 |u|+,
            // (BE2): tau (1 + dt b) = tau_n + dt kc v + dt n0 sigma0 |u|+.
            const double D = 1. + dt * rate;
            k.stiffness    = (old.stiffness + stiffness_source) / D;
            k.tension =
              (old.tension + tension_source + dt * k.stiffness * v) / D;
            // d/dv with dD/dv = dt alpha s, dkc/dv = -kc (dD/dv) / D.
            k.dtension_dv = dt * k.stiffness / D;
            k.dtension_ds =
              -dt * prm.alpha * (dt * v * k.stiffness / D + k.tension) / D;
          }
        else
          {
            // (MP1)-(MP2): exact solution of (B1)-(B2) over the step with
            // the rates frozen at their step means, x = dt b:
            //   kc  = kc_n E + phi1 dt n0 k0 |u|+,
            //   tau = tau_n E + phi1 dt n0 sigma0 |u|+
            //         + dt v (kc_n E + (phi1 - phi2) dt n0 k0 |u|+).
            const double       x = dt * rate; // dx/dv = dt alpha s
            const PhiFunctions f = phi_functions(x);
            k.stiffness = old.stiffness * f.E + f.phi1 * stiffness_source;
            const double Q =
              old.stiffness * f.E + (f.phi1 - f.phi2) * stiffness_source;
            const double dQ_dx =
              -old.stiffness * f.E +
              (2. * f.phi2 - f.phi1 - 2. * f.phi3) * stiffness_source;
            k.tension =
              old.tension * f.E + f.phi1 * tension_source + dt * v * Q;
            k.dtension_dv = dt * Q;
            k.dtension_ds =
              dt * prm.alpha *
              (-old.tension * f.E + (f.phi2 - f.phi1) * tension_source +
               dt * v * dQ_dx);
          }
        return k;
      }

      // (BE4): R = Es (e1D - ec) - tau - mu v,
      // (MP4): R = Es (e1D - e1D_n) - (tau - tau_n)
      //            + (psi1/psi2) (sigma_n - tau_n) - (mu/(dt psi2)) (ec-ec_n).
      ResidualValue
      residual(const double delta) const
      {
        ResidualValue r;
        const double  v       = delta / dt;
        r.kinetics            = kinetics(v);
        const double dtau_dec = r.kinetics.dtension_dv / dt;
        r.dresidual_ds        = -r.kinetics.dtension_ds / dt;
        if (scheme == BCSTimeScheme::backward_euler)
          {
            r.residual = prm.Es * (e1d - old.contractile_strain - delta) -
                         r.kinetics.tension - prm.mu * v;
            r.dresidual_plus_Es = -dtau_dec - prm.mu / dt;
            r.dresidual         = r.dresidual_plus_Es - prm.Es;
          }
        else
          {
            r.residual = prm.Es * (e1d - old.fibre_strain) -
                         (r.kinetics.tension - old.tension) +
                         psi1_over_psi2 * (old_stress - old.tension) -
                         inverse_compliance * delta;
            r.dresidual_plus_Es = Es_minus_inverse_compliance - dtau_dec;
            r.dresidual         = -inverse_compliance - dtau_dec;
          }
        return r;
      }

      // Magnitude of the terms of R, for the relative tolerance.
      double
      residual_scale(const double tension_at_zero_rate) const
      {
        return std::abs(prm.Es * (e1d - old.contractile_strain)) +
               std::abs(old_stress) + std::abs(old.tension) +
               std::abs(tension_at_zero_rate);
      }

      const BCSParameters &prm;
      const BCSTimeScheme  scheme;
      const BCSState      &old;
      const double         e1d;
      const double         dt;
      const double         abs_u;
      const double         stiffness_source; // dt n0 k0 |u|+
      const double         tension_source;   // dt n0 sigma0 |u|+
      const double         old_stress;       // Es (e1D_n - ec_n)
      double               psi1_over_psi2              = 0;
      double               inverse_compliance          = 0;
      double               Es_minus_inverse_compliance = 0;
    };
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
    require(mu > 0 && std::isfinite(mu), "mu", "> 0", mu);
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



  BCSTimeScheme
  BCSLaw::get_scheme() const
  {
    return scheme;
  }



  double
  BCSLaw::local_residual(const BCSState          &old,
                         const double             e1d_new,
                         const ElectricalCommand &command,
                         const double             dt,
                         const double             contractile_strain) const
  {
    AssertThrow(dt > 0, ExcMessage("BCS law: the time step must be > 0"));
    const LocalProblem problem(parameters, scheme, old, e1d_new, command, dt);
    return problem.residual(contractile_strain - old.contractile_strain)
      .residual;
  }



  BCSResponse
  BCSLaw::update(const BCSState          &old,
                 const double             e1d_new,
                 const ElectricalCommand &command,
                 const double             dt) const
  {
    AssertThrow(dt > 0, ExcMessage("BCS law: the time step must be > 0"));
    const LocalProblem problem(parameters, scheme, old, e1d_new, command, dt);

    BCSResponse response;
    response.state.fibre_strain = e1d_new;

    if (!parameters.series_element)
      {
        // (B4): rigid series element, ec = e1D, sigma = tau + mu v with the
        // mean rate v = (e1D - e1D_n)/dt. No local solve.
        const double   v = (e1d_new - old.fibre_strain) / dt;
        const Kinetics k = problem.kinetics(v);
        response.stress  = k.tension + parameters.mu * v;
        response.dstress_dstrain =
          (k.dtension_dv + sign(v) * k.dtension_ds + parameters.mu) / dt;
        response.state.stiffness          = k.stiffness;
        response.state.tension            = k.tension;
        response.state.contractile_strain = e1d_new;
        return response;
      }

    // Scalar equation R(ec) = 0 for ec = ec_n + delta. R is continuous and
    // decreasing, smooth except at delta = 0 (the kink of |dec/dt|): the
    // sign of R(ec_n) gives the branch (the sign of dec/dt), on which a
    // Newton iteration safeguarded by a bracket [lower, upper] is run.
    const ResidualValue at_zero = problem.residual(0.);
    const double        tolerance =
      relative_tolerance * problem.residual_scale(at_zero.kinetics.tension);
    AssertThrow(std::isfinite(at_zero.residual) && std::isfinite(tolerance),
                ExcBCSLocalSolveFailed(e1d_new, dt, at_zero.residual, 0));
    double        delta   = 0.;
    double        s       = 0.; // d|v|/dv at the current iterate
    ResidualValue current = at_zero;
    if (!(std::abs(at_zero.residual) <= tolerance))
      {
        s            = sign(at_zero.residual); // branch: one-sided at 0
        double lower = -std::numeric_limits<double>::infinity();
        double upper = std::numeric_limits<double>::infinity();
        (s > 0 ? lower : upper) = 0.;
        // Natural size of the increment (tau frozen), for bracket expansion.
        const double reference_step =
          std::abs(at_zero.residual) / (parameters.Es + parameters.mu / dt);
        while (!(std::abs(current.residual) <= tolerance))
          {
            AssertThrow(response.local_iterations < max_iterations &&
                          std::isfinite(current.residual),
                        ExcBCSLocalSolveFailed(e1d_new,
                                               dt,
                                               std::abs(current.residual) /
                                                 problem.residual_scale(
                                                   at_zero.kinetics.tension),
                                               response.local_iterations));

            const double dR   = current.derivative(s);
            double       next = delta - current.residual / dR;
            if (!(dR < 0.) || !(next > lower && next < upper))
              {
                // Newton left the bracket (or R' >= 0): bisect, or expand
                // towards the side on which the root lies.
                if (std::isfinite(lower) && std::isfinite(upper))
                  next = 0.5 * (lower + upper);
                else if (current.residual > 0.)
                  next = delta + 2. * std::max(std::abs(delta), reference_step);
                else
                  next = delta - 2. * std::max(std::abs(delta), reference_step);
              }
            const double step = next - delta;
            delta             = next;
            s                 = sign(delta);
            current           = problem.residual(delta);
            ++response.local_iterations;
            if (current.residual > 0.)
              lower = delta;
            else if (current.residual < 0.)
              upper = delta;
            // The increment is resolved to round-off: nothing left to gain.
            if (std::abs(step) <= 4. * std::numeric_limits<double>::epsilon() *
                                    std::abs(delta) &&
                std::abs(current.residual) <= 1e3 * tolerance)
              break;
          }
      }

    // Consistent tangent by the implicit function theorem: dR/de1D = Es, so
    // d ec/d e1D = -Es / R' and d sigma/d e1D = Es (1 + Es / R') (T).
    response.stress =
      parameters.Es * (e1d_new - old.contractile_strain - delta);
    response.dstress_dstrain =
      parameters.Es * current.derivative_plus_Es(s) / current.derivative(s);
    response.state.stiffness          = current.kinetics.stiffness;
    response.state.tension            = current.kinetics.tension;
    response.state.contractile_strain = old.contractile_strain + delta;
    return response;
  }
} // namespace sarcomere
