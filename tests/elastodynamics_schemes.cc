// The dynamic time schemes (doc/elastodynamics.md) on a unit cube of
// compressible neo-Hooke, from statistics.csv of runs of the executable:
// - released from a stretch of 1e-4 with no dissipation (generalised-alpha
//   with rho_inf = 1 over 100 periods, Newmark's average acceleration over
//   20), the total energy E = E_stored + E_kinetic stays within 1e-6 of
//   its initial value; with rho_inf = 0.5 and BDF2 it decays;
// - with viscosity, a spring-dashpot support and an initial velocity, the
//   errors of the tip displacement at t = 0.25 against a run with a step
//   four times smaller than the smallest: observed orders 2 for
//   generalised-alpha, Newmark's average acceleration and BDF2, and 1 for
//   Newmark with gamma = 0.6.
#include <algorithm>
#include <cmath>
#include <vector>

#include "tests.h"

namespace
{
  const char *SCENE = R"(
subsection Mesh
  set Type         = box
  set Subdivisions = 1, 1, 1
end
subsection Finite element
  set Polynomial degree = 1
end
subsection Materials
  set Passive law = neo-Hooke
  set Density     = 1000
  subsection neo-Hooke
    set Shear modulus = 1e4
    set Lame lambda   = 1e4
  end
end
subsection Active law
  set Type = none
end
subsection Boundary conditions
  set Dirichlet = 0: x; 2: y; 4: z
end
subsection Time integration
  set Scheme               = generalized-alpha
  set Initial displacement = 1e-4*x; 0; 0
end
subsection Time
  set End time  = 50
  set Time step = 0.0125
end
subsection Output
  set Directory    = run
  set Write VTU    = false
  set Print timing = false
  set Units        = SI
end
subsection Postprocessing
  set Points = tip: 1, 1, 1
end
)";

  // Runs the scene with the overrides; false if the run failed.
  bool
  run(const std::string &overrides)
  {
    std::string output;
    return run_sarcomere("scene.prm --quiet --set Output/Directory=run " +
                           overrides,
                         output) == 0;
  }

  // The largest |E - E_0| / E_0 of the run, and E_end / E_0.
  std::pair<double, double>
  energy_change()
  {
    const auto   columns = read_statistics("run/statistics.csv");
    const auto  &stored  = columns.at("stored_energy");
    const auto  &kinetic = columns.at("kinetic_energy");
    const double E_0     = stored[0] + kinetic[0];
    double       largest = 0;
    for (unsigned int i = 0; i < stored.size(); ++i)
      largest = std::max(largest, std::abs(stored[i] + kinetic[i] - E_0) / E_0);
    return {largest, (stored.back() + kinetic.back()) / E_0};
  }

  void
  check_energy()
  {
    struct Case
    {
      const char *name, *overrides;
      bool        conserving;
    };
    // The first period is about 0.5 s.
    const Case cases[] = {
      {"generalized-alpha, rho_inf = 1, 100 periods",
       "--set \"Time integration/Spectral radius=1\"",
       true},
      {"newmark, average acceleration, 20 periods",
       "--set \"Time integration/Scheme=newmark\" --set \"Time/End time=10\"",
       true},
      {"generalized-alpha, rho_inf = 0.5, 20 periods",
       "--set \"Time/End time=10\"",
       false},
      {"bdf2, 20 periods",
       "--set \"Time integration/Scheme=bdf2\" --set \"Time/End time=10\"",
       false}};
    for (const Case &c : cases)
      {
        if (!run(c.overrides))
          {
            deallog << c.name << ": the run FAILED" << std::endl;
            continue;
          }
        const auto [largest, ratio] = energy_change();
        if (c.conserving)
          deallog << c.name << ": |E - E_0| / E_0 < 1e-6: "
                  << (largest < 1e-6 ? "yes" : "NO") << std::endl;
        else
          deallog << c.name
                  << ": E_end / E_0 < 0.999: " << (ratio < 0.999 ? "yes" : "NO")
                  << std::endl;
      }
  }

  // The tip's x at the end of a run with step dt.
  double
  tip(const std::string &scheme, const double dt)
  {
    const std::string overrides =
      scheme + " --set \"Time/End time=0.25\" --set \"Time/Time step=" +
      Utilities::to_string(dt) +
      "\" --set \"Materials/Viscosity=50\""
      " --set \"Time integration/Initial velocity=0.01*x; 0.005*x*y; 0\""
      " --set \"Boundary conditions/Robin normal boundary ids=1\""
      " --set \"Boundary conditions/Robin normal stiffness=1e4\""
      " --set \"Boundary conditions/Robin normal damping=500\"";
    if (!run(overrides))
      return std::nan("");
    return read_statistics("run/statistics.csv").at("tip:x").back();
  }

  void
  check_orders()
  {
    const std::pair<const char *, const char *> schemes[] = {
      {"generalized-alpha, rho_inf = 0.5", ""},
      {"newmark, average acceleration",
       "--set \"Time integration/Scheme=newmark\""},
      {"bdf2", "--set \"Time integration/Scheme=bdf2\""},
      {"newmark, gamma = 0.6, beta = 0.3025",
       "--set \"Time integration/Scheme=newmark\" "
       "--set \"Time integration/Gamma=0.6\" "
       "--set \"Time integration/Beta=0.3025\""}};
    const std::vector<double> steps = {0.02, 0.01, 0.005};
    for (const auto &[name, overrides] : schemes)
      {
        const double        reference = tip(overrides, steps.back() / 4);
        std::vector<double> errors;
        for (const double dt : steps)
          errors.push_back(std::abs(tip(overrides, dt) - reference));
        deallog << name << ": observed orders";
        for (unsigned int i = 1; i < errors.size(); ++i)
          deallog << ' ' << std::fixed << std::setprecision(1)
                  << std::log2(errors[i - 1] / errors[i]);
        deallog << std::defaultfloat << std::endl;
      }
  }
} // namespace

int
main()
{
  LogInitializer log(6, false);
  write_file("scene.prm", SCENE);
  check_energy();
  check_orders();
}
