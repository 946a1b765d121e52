// The global Jacobian with the BCS law active against central finite
// differences of the residual, on a beam through which an activation front
// runs (points before, at and after Td in the same step), for both time
// schemes and with a rigid series element, after a few accepted steps (so
// that kc, tau_c and the strain history are not zero).
#include <deal.II/lac/vector.h>

#include <sarcomere/scene.h>
#include <sarcomere/solver/solid.h>

#include <random>

#include "tests.h"

using namespace sarcomere;

void
check(const std::string &name, const std::vector<std::string> &settings)
{
  std::vector<std::string> overrides = {
    "Mesh/Subdivisions=4, 1, 1",
    "Mesh/Distortion=0.1",
    "Output/Write VTU=false",
    "Output/Print timing=false",
    "Activation/Depolarization time=0.004 + x / 0.5",
    "Time/Time step=0.002"};
  overrides.insert(overrides.end(), settings.begin(), settings.end());
  Scene scene;
  scene.read(std::string(SARCOMERE_SOURCE_DIR) + "/prm/beam_twitch.prm",
             overrides);
  Solid solid(scene);
  solid.setup();
  for (unsigned int n = 1; n <= 8; ++n)
    AssertThrow(solid.solve_time_step(0.002 * n).converged,
                ExcMessage("Newton failed"));

  // Linearisation point: the accepted state plus a perturbation of about
  // 1 % strain, for the step to t = 0.018 s (the front at x = 7 mm).
  VectorType                             u = solid.get_solution();
  std::mt19937                           rng(1);
  std::uniform_real_distribution<double> uniform(-1, 1);
  for (auto &&value : u)
    value += 1e-6 * uniform(rng);
  solid.get_zero_constraints().set_zero(u);
  VectorType direction = u;
  for (auto &&value : direction)
    value = uniform(rng);
  solid.get_zero_constraints().set_zero(direction);

  const double t = 0.018;
  VectorType   residual;
  solid.assemble(u, t, &residual, &solid.get_system_matrix());
  VectorType Kd = u;
  solid.get_system_matrix().vmult(Kd, direction);

  const double h    = 1e-9;
  VectorType   plus = u, minus = u, r_plus, r_minus;
  plus.add(h, direction);
  minus.add(-h, direction);
  solid.assemble(plus, t, &r_plus, nullptr);
  solid.assemble(minus, t, &r_minus, nullptr);
  VectorType fd = r_plus;
  fd -= r_minus;
  fd /= 2 * h;
  fd -= Kd;
  const double relative = fd.l2_norm() / Kd.l2_norm();
  deallog << name << ": DoFs " << u.size() << ", |K d - FD| / |K d| "
          << (relative < 1e-6 ? "< 1e-6  (yes)" : "LARGE  (NO)") << std::endl;
}

int
main()
{
  LogInitializer log(2);
  check("BCS mid-point", {});
  check("BCS backward Euler", {"Active law/BCS/Time scheme=backward Euler"});
  check("BCS rigid series element", {"Active law/BCS/Series element=false"});
}
