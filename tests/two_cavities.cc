// Two cavities in one scene, each with its own pressure unknown: the faces
// z = 0 and z = 1 of a box, closed through points 1 below and 2 above it
// (the cones of volume 1/3 and 2/3 over the unit faces), each
// ejecting into a two-element Windkessel while the box is stretched along
// x. With the Jacobian rebuilt at every iterate, Newton's method on (u, p1,
// p2) with the 2 x 2 Schur complement converges quadratically (estimated
// order above 1.6 at the last iterate above round-off, where a Jacobian
// with a wrong border gives about 1), and at every
// accepted step each pressure satisfies its backward-Euler Windkessel
// equation with the volumes of the solver to round-off.
#include <sarcomere/scene.h>
#include <sarcomere/solver/solid.h>

#include <algorithm>
#include <cmath>

#include "tests.h"

using namespace sarcomere;

int
main()
{
  LogInitializer log(4);
  const double   R = 10, C = 1;
  write_file("scene.prm",
             "subsection Mesh\n set Subdivisions = 2, 2, 2\nend\n"
             "subsection Finite element\n set Polynomial degree = 2\nend\n"
             "subsection Boundary conditions\n set Dirichlet = 0: xyz; 1: x\n"
             " set Dirichlet displacement = 0.1 * t * x; 0; 0\nend\n"
             "subsection Cavities\n set Boundary ids = lv: 4; rv: 5\n"
             " set Base points = lv: 0.5, 0.5, -1; rv: 0.5, 0.5, 3\nend\n"
             "subsection Circulation\n set Model = two-element windkessel\n"
             " subsection two-element windkessel\n  set Resistance = 10\n"
             "  set Compliance = 1\n end\nend\n"
             "subsection Nonlinear solver\n"
             " set Jacobian update = every iteration\nend\n"
             "subsection Output\n set Print timing = false\n"
             " set Write VTU = false\nend\n");
  Scene scene;
  scene.read("scene.prm", {});
  Solid solid(scene);
  solid.setup();
  std::vector<double> V_old = solid.cavity_volumes(), p_old = {0, 0};
  deallog << "V(0) = " << V_old[0] << ", " << V_old[1] << " (exact 1/3 and 2/3)"
          << std::endl;
  const double dt = 0.25;
  for (unsigned int n = 1; n <= 4; ++n)
    {
      const NewtonReport report = solid.solve_time_step(n * dt);

      const auto  &r     = report.residuals;
      const double floor = 1e-12 * *std::max_element(r.begin(), r.end());
      double       order = 0;
      for (unsigned int k = 1; k + 1 < r.size(); ++k)
        if (r[k + 1] > floor)
          order = std::log(r[k + 1] / r[k]) / std::log(r[k] / r[k - 1]);
      StateMap state;
      solid.save(state);
      const std::vector<double> &V         = solid.cavity_volumes();
      const std::vector<double> &p         = state["cavities/pressures"];
      double                     equations = 0;
      for (unsigned int k = 0; k < 2; ++k)
        equations =
          std::max(equations,
                   std::abs(p[k] -
                            (C * p_old[k] - (V[k] - V_old[k])) / (C + dt / R)) /
                     std::max(std::abs(p[k]), 1e-8));
      deallog << "t = " << n * dt << ": converged "
              << (report.converged ? "yes" : "NO") << ", quadratic "
              << (order > 1.6 ? "yes" : "NO") << ", Windkessel equations "
              << (equations < 1e-10 ? "hold" : "FAIL") << "; V = " << V[0]
              << ", " << V[1] << "; p = " << p[0] << ", " << p[1] << std::endl;
      V_old = V;
      p_old = p;
    }
}
