// Independent high-accuracy reference solutions of the BCS ODE system
// ((B1)-(B4) and the command (C1) of doc/bcs_time_discretisation.md §1) for
// the verification tests and the benchmark.
//
// The system is integrated in the variables (kc, tau_c, sigma_1D) rather than
// (kc, tau_c, ec), so that the error control acts on the stress itself:
//   dec/dt       = (sigma - tau) / mu                     (Hill-Maxwell)
//   dkc/dt       = -(|u| + alpha |dec/dt|) kc + n0 k0 |u|+
//   dtau/dt      = -(|u| + alpha |dec/dt|) tau + kc dec/dt + n0 sigma0 |u|+
//   dsigma/dt    = Es (de1D/dt - dec/dt)
// (rigid series element: dec/dt = de1D/dt and sigma = tau + mu de1D/dt).
// Nothing here is shared with BCSLaw: only the parameter values are read.
//
// Two adaptive integrators of different families are available, both from
// the SUNDIALS libraries that deal.II already links: IDAS (variable-order
// BDF, the method of CVODE, in residual form F = y' - f(t, y)) and ARKODE
// (ARKStep, 5th-order L-stable SDIRK). Both are restarted at every switch of
// u(t) and at every sign change of dec/dt (root finding), where f has a
// kink, and are stopped exactly at every output time (no interpolation).
#ifndef sarcomere_tests_bcs_reference_h
#define sarcomere_tests_bcs_reference_h

#include <sarcomere/active_laws/bcs_law.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

#include <arkode/arkode_arkstep.h>
#include <idas/idas.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>

namespace bcs_reference
{
  struct Problem
  {
    sarcomere::BCSParameters      parameters;
    double                        depolarization_time       = 0.1;
    double                        action_potential_duration = 0.3;
    double                        heart_period              = 0.85;
    std::function<double(double)> fibre_strain      = [](double) { return 0.; };
    std::function<double(double)> fibre_strain_rate = [](double) { return 0.; };
    // Initial kc and tau_c; the initial stress is sigma_1D(0) = tau_c(0)
    // (the Hill-Maxwell element in equilibrium, doc §9).
    double initial_stiffness = 0.;
    double initial_tension   = 0.;
  };

  enum class Integrator
  {
    ida_bdf,
    arkode_sdirk5
  };

  // Values at t_j = j * output_step, j = 0, ..., n_steps.
  struct Solution
  {
    std::vector<double> time, stress, stiffness, tension, contractile_strain;
  };

  namespace internal
  {
    struct Data
    {
      const Problem *problem;
      double         u; // value of the command on the current segment
    };

    inline double
    contractile_rate(const Data &d, const double t, const N_Vector y)
    {
      const auto &p = d.problem->parameters;
      if (!p.series_element)
        return d.problem->fibre_strain_rate(t);
      return (NV_Ith_S(y, 2) - NV_Ith_S(y, 1)) / p.mu;
    }

    inline void
    rhs(const Data &d, const double t, const N_Vector y, N_Vector ydot)
    {
      const auto  &p     = d.problem->parameters;
      const double kc    = NV_Ith_S(y, 0);
      const double tau   = NV_Ith_S(y, 1);
      const double rate  = contractile_rate(d, t, y);
      const double pos_u = std::max(d.u, 0.);
      const double decay = std::abs(d.u) + p.alpha * std::abs(rate);
      NV_Ith_S(ydot, 0)  = -decay * kc + p.n0 * p.k0 * pos_u;
      NV_Ith_S(ydot, 1)  = -decay * tau + kc * rate + p.n0 * p.sigma0 * pos_u;
      NV_Ith_S(ydot, 2) =
        p.series_element ? p.Es * (d.problem->fibre_strain_rate(t) - rate) : 0.;
    }

    inline int
    ida_residual(double t, N_Vector y, N_Vector yp, N_Vector r, void *data)
    {
      rhs(*static_cast<Data *>(data), t, y, r);
      for (unsigned int i = 0; i < 3; ++i)
        NV_Ith_S(r, i) = NV_Ith_S(yp, i) - NV_Ith_S(r, i);
      return 0;
    }

    inline int
    ida_root(double t, N_Vector y, N_Vector, double *g, void *data)
    {
      g[0] = contractile_rate(*static_cast<Data *>(data), t, y);
      return 0;
    }

    inline int
    ark_rhs(double t, N_Vector y, N_Vector ydot, void *data)
    {
      rhs(*static_cast<Data *>(data), t, y, ydot);
      return 0;
    }

    inline int
    ark_root(double t, N_Vector y, double *g, void *data)
    {
      g[0] = contractile_rate(*static_cast<Data *>(data), t, y);
      return 0;
    }

    inline void
    check(const int flag, const char *what)
    {
      if (flag < 0)
        throw std::runtime_error(std::string("reference solver: ") + what +
                                 " failed with flag " + std::to_string(flag));
    }

    // u(t) of (C1), written out independently of electrical_command.
    inline double
    command(const Problem &p, const double t)
    {
      const auto &prm = p.parameters;
      if (t < p.depolarization_time)
        return -prm.krs;
      const double s = std::fmod(t - p.depolarization_time, p.heart_period);
      return (s < p.action_potential_duration) ? prm.katp : -prm.krs;
    }
  } // namespace internal

  // Integrates the problem from its initial state (by default the rest
  // state kc = tau = 0, sigma = 0 at e1D(0)) and returns the solution at
  // n_steps + 1 equidistant times.
  inline Solution
  solve(const Problem     &problem,
        const double       output_step,
        const unsigned int n_steps,
        const Integrator   integrator,
        const double       relative_tolerance = 1e-11)
  {
    using namespace internal;
    const auto  &prm   = problem.parameters;
    const double t_end = n_steps * output_step;

    // Segment boundaries: every switch of u in (0, t_end).
    std::vector<double> switches;
    for (double beat = problem.depolarization_time; beat < t_end;
         beat += problem.heart_period)
      for (const double t : {beat, beat + problem.action_potential_duration})
        if (t > 0 && t < t_end)
          switches.push_back(t);
    switches.push_back(t_end);
    std::sort(switches.begin(), switches.end());

    SUNContext ctx;
    check(SUNContext_Create(nullptr, &ctx), "SUNContext_Create");
    N_Vector y     = N_VNew_Serial(3, ctx);
    N_Vector yp    = N_VNew_Serial(3, ctx);
    N_Vector atol  = N_VNew_Serial(3, ctx);
    NV_Ith_S(y, 0) = problem.initial_stiffness;
    NV_Ith_S(y, 1) = problem.initial_tension;
    NV_Ith_S(y, 2) = prm.series_element ? problem.initial_tension : 0.;
    const double stress_scale = std::max(prm.n0 * prm.sigma0, 1.);
    NV_Ith_S(atol, 0)  = 1e-3 * relative_tolerance * std::max(prm.k0, 1.);
    NV_Ith_S(atol, 1)  = 1e-3 * relative_tolerance * stress_scale;
    NV_Ith_S(atol, 2)  = 1e-3 * relative_tolerance * stress_scale;
    SUNMatrix       A  = SUNDenseMatrix(3, 3, ctx);
    SUNLinearSolver LS = SUNLinSol_Dense(y, A, ctx);

    Data data{&problem, internal::command(problem, 0.)};
    rhs(data, 0., y, yp);

    void *mem = nullptr;
    if (integrator == Integrator::ida_bdf)
      {
        mem = IDACreate(ctx);
        check(IDAInit(mem, ida_residual, 0., y, yp), "IDAInit");
        check(IDASVtolerances(mem, relative_tolerance, atol), "IDATol");
        check(IDASetLinearSolver(mem, LS, A), "IDASetLinearSolver");
        check(IDASetUserData(mem, &data), "IDASetUserData");
        check(IDASetMaxNumSteps(mem, 1000000), "IDASetMaxNumSteps");
        check(IDARootInit(mem, 1, ida_root), "IDARootInit");
        // dec/dt = 0 identically at rest: no warning about it.
        check(IDASetNoInactiveRootWarn(mem), "IDASetNoInactiveRootWarn");
      }
    else
      {
        mem = ARKStepCreate(nullptr, ark_rhs, 0., y, ctx);
        check(ARKStepSVtolerances(mem, relative_tolerance, atol), "ARKTol");
        check(ARKStepSetLinearSolver(mem, LS, A), "ARKStepSetLinearSolver");
        check(ARKStepSetUserData(mem, &data), "ARKStepSetUserData");
        check(ARKStepSetOrder(mem, 5), "ARKStepSetOrder");
        check(ARKStepSetMaxNumSteps(mem, 1000000), "ARKStepSetMaxNumSteps");
        check(ARKStepRootInit(mem, 1, ark_root), "ARKStepRootInit");
        check(ARKStepSetNoInactiveRootWarn(mem),
              "ARKStepSetNoInactiveRootWarn");
      }

    // Times closer than this are the same (switches that fall on outputs).
    const double same_time  = 1e-9 * output_step;
    unsigned int segment    = 0; // u is constant up to switches[segment]
    unsigned int n_restarts = 0;
    const auto   restart    = [&](const double t) {
      while (segment + 1 < switches.size() &&
             switches[segment] <= t + same_time)
        ++segment;
      if (++n_restarts > 1000000)
        throw std::runtime_error("reference solver: too many restarts");
      data.u = internal::command(problem, 0.5 * (t + switches[segment]));
      rhs(data, t, y, yp);
      if (integrator == Integrator::ida_bdf)
        check(IDAReInit(mem, t, y, yp), "IDAReInit");
      else
        check(ARKStepReInit(mem, nullptr, ark_rhs, t, y), "ARKStepReInit");
    };

    Solution   solution;
    const auto record = [&](const double t) {
      const double rate = contractile_rate(data, t, y);
      solution.time.push_back(t);
      solution.stiffness.push_back(NV_Ith_S(y, 0));
      solution.tension.push_back(NV_Ith_S(y, 1));
      solution.stress.push_back(
        prm.series_element ? NV_Ith_S(y, 2) : NV_Ith_S(y, 1) + prm.mu * rate);
      solution.contractile_strain.push_back(
        problem.fibre_strain(t) -
        (prm.series_element ? NV_Ith_S(y, 2) / prm.Es : 0.));
    };
    record(0.);

    double t = 0.;
    restart(0.);
    for (unsigned int j = 1; j <= n_steps; ++j)
      {
        const double t_out = j * output_step;
        while (t < t_out - same_time)
          {
            // Stop at the next switch or output time, whichever is first.
            const double next_switch = switches[segment];
            const double t_stop =
              (next_switch < t_out - same_time) ? next_switch : t_out;
            double t_reached = t;
            int    flag;
            if (integrator == Integrator::ida_bdf)
              {
                check(IDASetStopTime(mem, t_stop), "IDASetStopTime");
                flag = IDASolve(mem, t_stop, &t_reached, y, yp, IDA_NORMAL);
                check(flag, "IDASolve");
              }
            else
              {
                check(ARKStepSetStopTime(mem, t_stop), "ARKStepSetStopTime");
                flag = ARKStepEvolve(mem, t_stop, y, &t_reached, ARK_NORMAL);
                check(flag, "ARKStepEvolve");
              }
            const bool root = (integrator == Integrator::ida_bdf) ?
                                (flag == IDA_ROOT_RETURN) :
                                (flag == ARK_ROOT_RETURN);
            if (root && t_reached < t_stop - same_time)
              {
                // Sign change of dec/dt: restart past the kink of |dec/dt|.
                t = t_reached;
                restart(t);
                continue;
              }
            t = t_stop;
            if (next_switch <= t + same_time)
              restart(t);
          }
        record(t_out);
      }

    if (integrator == Integrator::ida_bdf)
      IDAFree(&mem);
    else
      ARKStepFree(&mem);
    SUNLinSolFree(LS);
    SUNMatDestroy(A);
    N_VDestroy(atol);
    N_VDestroy(yp);
    N_VDestroy(y);
    SUNContext_Free(&ctx);
    return solution;
  }
  inline std::string
  scientific(const double x, const int significant_digits = 3)
  {
    char buffer[64];
    std::snprintf(buffer, sizeof(buffer), "%.*e", significant_digits - 1, x);
    return buffer;
  }

  inline std::string
  fixed(const double x, const int decimals = 2)
  {
    char buffer[64];
    std::snprintf(buffer, sizeof(buffer), "%.*f", decimals, x);
    return buffer;
  }
  // Runs BCSLaw::update(old, e1D, t_n, t_{n+1}, activation) over n_steps
  // steps of length dt from the initial state of the problem
  // (BCSLaw::initial_state), with e1D(t) and u(t) of the problem; returns
  // sigma_1D, tau_c and kc at t_n.
  struct LawRun
  {
    std::vector<double> stress, tension, stiffness;
    unsigned long       n_updates = 0, n_iterations = 0;
  };

  inline LawRun
  run_law(const sarcomere::BCSLaw &law,
          const Problem           &problem,
          const double             dt,
          const unsigned int       n_steps)
  {
    sarcomere::BCSState state = law.initial_state(problem.initial_stiffness,
                                                  problem.initial_tension,
                                                  problem.fibre_strain(0.));
    const sarcomere::BCSActivation activation = {
      problem.depolarization_time,
      problem.action_potential_duration,
      problem.heart_period};
    LawRun run;
    run.stress.push_back(problem.initial_tension);
    run.tension.push_back(problem.initial_tension);
    run.stiffness.push_back(problem.initial_stiffness);
    for (unsigned int n = 0; n < n_steps; ++n)
      {
        const double                 t0 = n * dt, t1 = (n + 1) * dt;
        const sarcomere::BCSResponse response =
          law.update(state, problem.fibre_strain(t1), t0, t1, activation);
        state = response.state;
        run.stress.push_back(response.stress);
        run.tension.push_back(state.tension);
        run.stiffness.push_back(state.stiffness);
        ++run.n_updates;
        run.n_iterations += response.local_iterations;
      }
    return run;
  }

  // max_{n >= 1} |x_n - x_ref(t_n)| / scale for x = sigma_1D (or tau_c); the
  // reference grid must contain the grid of the run. n = 0 is the initial
  // state, not computed by the law (with a rigid series element
  // sigma_1D(0) = mu de1D/dt(0) is not part of the state).
  inline double
  max_error(const std::vector<double> &values,
            const std::vector<double> &reference_values,
            const double               dt,
            const double               reference_step,
            const double               scale)
  {
    const double ratio  = dt / reference_step;
    const auto   stride = static_cast<unsigned int>(std::lround(ratio));
    if (std::abs(ratio - stride) > 1e-9 ||
        (values.size() - 1) * stride >= reference_values.size())
      throw std::runtime_error("max_error: grids do not match");
    double error = 0;
    for (unsigned int n = 1; n < values.size(); ++n)
      error =
        std::max(error, std::abs(values[n] - reference_values[n * stride]));
    return error / scale;
  }

  // Errors of a law against the reference for a list of time steps (each a
  // multiple of the reference output step), over [0, t_end].
  struct Convergence
  {
    std::vector<double> time_steps, stress_errors, tension_errors,
      stiffness_errors;
    double mean_iterations = 0; // local Newton its per update
  };

  inline Convergence
  convergence(const sarcomere::BCSLaw   &law,
              const Problem             &problem,
              const Solution            &reference,
              const std::vector<double> &time_steps)
  {
    const double reference_step = reference.time[1] - reference.time[0];
    const double t_end          = reference.time.back();
    const double sigma0         = problem.parameters.sigma0;
    Convergence  result;
    double       n_updates = 0, n_iterations = 0;
    for (const double dt : time_steps)
      {
        const auto n_steps = static_cast<unsigned int>(std::lround(t_end / dt));
        const LawRun run   = run_law(law, problem, dt, n_steps);
        result.time_steps.push_back(dt);
        result.stress_errors.push_back(
          max_error(run.stress, reference.stress, dt, reference_step, sigma0));
        result.tension_errors.push_back(max_error(
          run.tension, reference.tension, dt, reference_step, sigma0));
        result.stiffness_errors.push_back(max_error(run.stiffness,
                                                    reference.stiffness,
                                                    dt,
                                                    reference_step,
                                                    problem.parameters.k0));
        n_updates += run.n_updates;
        n_iterations += run.n_iterations;
      }
    result.mean_iterations = n_iterations / n_updates;
    return result;
  }

  // Prints errors (sigma_1D and tau_c relative to sigma0, kc relative to
  // k0) and observed orders; `out` is deallog in the tests. Backward Euler
  // must show order 1 in sigma_1D (orders in [0.9, 1.1]); the mid-point
  // scheme order 2 in sigma_1D, tau_c and kc, checked as: error/dt^2 varies
  // by less than a factor 4 (the constant depends on where switches and sign
  // changes of dec/dt fall inside the steps, so single orders scatter).
  // Checks skip the first (largest) time step.
  template <typename Stream>
  void
  print_convergence(Stream &out, const char *name, const Convergence &c)
  {
    const bool   second_order = std::string(name) == "midpoint";
    const auto   n            = c.time_steps.size();
    const double ms           = 1e3;
    for (unsigned int i = 0; i < n; ++i)
      out << name << " dt = " << fixed(c.time_steps[i] * ms, 2)
          << " ms: max error: sigma_1D " << scientific(c.stress_errors[i])
          << ", tau_c " << scientific(c.tension_errors[i]) << ", kc "
          << scientific(c.stiffness_errors[i]) << std::endl;
    const std::vector<double> *all_errors[] = {&c.stress_errors,
                                               &c.tension_errors,
                                               &c.stiffness_errors};
    const char                *labels[]     = {" sigma_1D", " tau_c", " kc"};
    for (unsigned int k = 0; k < 3; ++k)
      {
        const auto &errors = *all_errors[k];
        out << name << labels[k] << " orders:";
        for (unsigned int i = 1; i < n; ++i)
          out << ' ' << fixed(std::log2(errors[i - 1] / errors[i]));
        out << std::endl;
      }
    if (!second_order)
      {
        bool ok = true;
        for (unsigned int i = 2; i < n; ++i)
          {
            const double order =
              std::log2(c.stress_errors[i - 1] / c.stress_errors[i]);
            ok = ok && order >= 0.9 && order <= 1.1;
          }
        out << name << " sigma_1D orders (without the first) in [0.9, 1.1]: "
            << (ok ? "yes" : "no") << std::endl;
      }
    else
      for (unsigned int k = 0; k < 3; ++k)
        {
          const auto &errors = *all_errors[k];
          double      lo = 1e300, hi = 0;
          out << name << labels[k] << " error / dt^2 [1/s^2]:";
          for (unsigned int i = 1; i < n; ++i)
            {
              const double C = errors[i] / (c.time_steps[i] * c.time_steps[i]);
              lo             = std::min(lo, C);
              hi             = std::max(hi, C);
              out << ' ' << scientific(C);
            }
          out << std::endl;
          out << name << labels[k]
              << " second order (error/dt^2 within a factor 4, without the "
              << "first): " << (hi < 4 * lo ? "yes" : "no") << std::endl;
        }
  }

} // namespace bcs_reference

#endif
