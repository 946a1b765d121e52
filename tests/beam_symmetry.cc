// A scene that is symmetric in y and z stays symmetric to round-off: the
// twitching beam of prm/beam_twitch.prm (1 ms steps) through the steps at
// which the activation front reaches Gauss points whose Td falls exactly on
// a step end (t = 13, 21, 25 ms). The tip moved sideways there by up to
// 0.57 um (4 % of its axial motion) while the law had a short cut before
// depolarisation that y-z-symmetric points, whose interpolated Td differ by
// one ulp, took or did not take.
#include <sarcomere/scene.h>
#include <sarcomere/solver/solid.h>

#include <cmath>

#include "tests.h"

using namespace sarcomere;

int
main()
{
  LogInitializer log(2);
  Scene          scene;
  scene.read(std::string(SARCOMERE_SOURCE_DIR) + "/prm/beam_twitch.prm",
             {"Time/End time=0.03",
              "Output/Write VTU=false",
              "Output/Print timing=false"});
  Solid solid(scene);
  solid.setup();
  double max_lateral = 0, max_axial = 0;
  for (unsigned int n = 1; n <= 30; ++n)
    {
      const NewtonReport report = solid.solve_time_step(1e-3 * n);
      AssertThrow(report.converged, ExcMessage("Newton failed"));
      const Point<3> tip = solid.point_positions()[0];
      const double   lateral =
        std::max(std::abs(tip[1] - 0.0005), std::abs(tip[2] - 0.0005));
      max_lateral = std::max(max_lateral, lateral);
      max_axial   = std::max(max_axial, std::abs(tip[0] - 0.01));
      if (n == 13 || n == 21 || n == 25)
        deallog << "t = " << n << " ms: lateral / axial tip motion "
                << (lateral / std::abs(tip[0] - 0.01) < 1e-9 ? "< 1e-9" :
                                                               "LARGE")
                << std::endl;
    }
  deallog << "axial tip motion " << max_axial * 1e6
          << " um; largest lateral / axial "
          << (max_lateral / max_axial < 1e-9 ? "< 1e-9  (symmetric: yes)" :
                                               "  (symmetric: NO)")
          << std::endl;
}
