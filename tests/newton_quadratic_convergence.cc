// KINSOL with the AD Jacobian rebuilt at every iterate (Nonlinear solver/
// Jacobian update = every iteration) converges quadratically on Land 2015
// Problem 1
// (coarse mesh, the load in five steps): the estimated order
// q_k = log(r_{k+1}/r_k) / log(r_k/r_{k-1}) of the residual max-norms r_k
// approaches 2 in the last iterations above round-off.
#include <sarcomere/scene.h>
#include <sarcomere/solver/solid.h>

#include <algorithm>
#include <cmath>

#include "tests.h"

using namespace sarcomere;

int
main()
{
  LogInitializer log(2);
  Scene          scene;
  scene.read(std::string(SARCOMERE_SOURCE_DIR) + "/prm/land2015_problem1.prm",
             {"Mesh/Subdivisions=10, 1, 1",
              "Output/Print timing=false",
              "Nonlinear solver/Jacobian update=every iteration"});
  // The strategy in effect after parsing (deal.II 9.4 re-sets it from the
  // KINSOL entries): plain Newton, the measured faster choice.
  deallog << "KINSOL strategy: "
          << (scene.nonlinear_solver.kinsol.strategy ==
                  SUNDIALS::KINSOL<VectorType>::AdditionalData::newton ?
                "newton" :
                "NOT newton")
          << std::endl;
  Solid solid(scene);
  solid.setup();
  for (const double t : {0.2, 0.4, 0.6, 0.8, 1.0})
    {
      const NewtonReport report = solid.solve_time_step(t);
      deallog << "t = " << t << ": converged "
              << (report.converged ? "yes" : "NO") << ", " << report.iterations
              << " iterations, residuals";
      for (const double r : report.residuals)
        deallog << ' ' << r;
      deallog << std::endl;

      // Orders from the iterations whose residual is above round-off
      // (1e-12 of the largest residual of the step).
      const auto  &r          = report.residuals;
      const double floor      = 1e-12 * *std::max_element(r.begin(), r.end());
      double       last_order = 0;
      for (unsigned int k = 1; k + 1 < r.size(); ++k)
        if (r[k + 1] > floor)
          last_order = std::log(r[k + 1] / r[k]) / std::log(r[k] / r[k - 1]);
      deallog << "  order of the last iteration above round-off: "
              << std::round(10 * last_order) / 10
              << (last_order > 1.8 ? "  (quadratic: yes)" : "  (quadratic: NO)")
              << std::endl;
    }
  const Point<3> tip = solid.point_positions()[0];
  deallog.precision(5);
  deallog << "tip z = " << tip[2] << std::endl;
}
