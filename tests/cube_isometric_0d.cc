// The isometric cube (prm/cube_isometric.prm, coarser in time): the
// deformation stays F = I, and sigma1D at every quadrature point equals the
// 0D BCS kernel driven by the same electrical command with e1D = 0; the
// twitch rises to about n0 sigma0 and decays at about krs after
// repolarisation.
#include <sarcomere/active_laws/bcs_active_law.h>
#include <sarcomere/scene.h>
#include <sarcomere/solver/solid.h>

#include <cmath>

#include "tests.h"

using namespace sarcomere;

int
main()
{
  LogInitializer log(4);
  Scene          scene;
  scene.read(std::string(SARCOMERE_SOURCE_DIR) + "/prm/cube_isometric.prm",
             {"Time/Time step=0.005",
              "Output/Print timing=false",
              "Output/Write VTU=false"});
  Solid solid(scene);
  solid.setup();

  const BCSLaw &law =
    dynamic_cast<const BCSActiveLaw &>(*scene.active_law).kernel();
  const BCSParameters &p = law.get_parameters();
  BCSState             state;
  double               max_difference = 0, max_displacement = 0;
  unsigned int         max_newton = 0;
  const double         dt         = scene.time.time_step;
  for (unsigned int n = 1; n * dt <= scene.time.end_time + 1e-12; ++n)
    {
      const double       t      = n * dt;
      const NewtonReport report = solid.solve_time_step(t);
      AssertThrow(report.converged, ExcMessage("Newton failed"));
      max_newton = std::max(max_newton, report.iterations);

      double stress_0d = 0;
      {
        const BCSResponse r =
          law.update(state, 0., t - dt, t, BCSActivation{0.1, 0.3, 0.85});
        state     = r.state;
        stress_0d = r.stress;
      }
      for (const double s : solid.active_stresses())
        max_difference =
          std::max(max_difference, std::abs(s - stress_0d) / p.sigma0);
      max_displacement =
        std::max(max_displacement, solid.get_solution().linfty_norm());
      if (n % 20 == 0)
        deallog << "t = " << t
                << "  sigma1D / sigma0 = " << stress_0d / p.sigma0 << std::endl;
    }
  deallog << "max |sigma1D(qp) - sigma1D(0D)| / sigma0 = " << max_difference
          << (max_difference < 1e-10 ? "  (equal: yes)" : "  (equal: NO)")
          << std::endl;
  deallog << "max |u| = " << max_displacement
          << ", max Newton iterations per step " << max_newton << std::endl;
}
