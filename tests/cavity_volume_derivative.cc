// The borders of the coupled cavity system (doc/heartbeat.md, eqs. H.6-H.7)
// against central finite differences on the human-sized ellipsoid, at a
// random deformed state with a cavity pressure:
// - dV/du . d against (V(u + h d) - V(u - h d)) / 2h,
// - g = dR/dp_cav = -dV/du against (R(p + h) - R(p - h)) / 2h,
// - the Jacobian (cavity pressure and spring-dashpot supports included)
//   against differences of the residual,
// and V(0) against the exact volume of the cavity of the ellipsoid, with
// curved faces and with flat ones (Finite element/Mapping degree = 1).
#include <sarcomere/scene.h>
#include <sarcomere/solver/solid.h>

#include <cmath>
#include <random>

#include "tests.h"

using namespace sarcomere;

int
main()
{
  LogInitializer log(2);
  write_file(
    "scene.prm",
    "subsection Mesh\n set Type = truncated ellipsoid\n"
    " set Ellipsoid endocardial radii = 0.025, 0.090\n"
    " set Ellipsoid epicardial radii = 0.035, 0.097\n"
    " set Ellipsoid base z = 0.010\n set Ellipsoid transmural cells = 1\n"
    " set Ellipsoid surface refinements = 1\nend\n"
    "subsection Materials\n set Passive law = Guccione\n"
    " set Incompressibility = penalty\n set Bulk modulus = 1e5\n"
    " subsection Guccione\n  set C = 200\n end\nend\n"
    "subsection Fibres\n set Source = ellipsoid helix\nend\n"
    "subsection Boundary conditions\n set Robin normal boundary ids = 2\n"
    " set Robin normal stiffness = 1e6\n set Robin normal damping = 5e3\n"
    " set Robin boundary ids = 0\n set Robin stiffness = 1e5\n"
    " set Robin damping = 5e3\nend\n"
    "subsection Cavities\n set Boundary ids = lv: 1\n"
    " set Base points = lv: 0, 0, 0.010\nend\n"
    "subsection Circulation\n set Model = windkessel\nend\n"
    "subsection Output\n set Print timing = false\nend\n");
  Scene scene;
  scene.read("scene.prm", {});
  Solid solid(scene);
  solid.setup();
  Assembler &assembler = solid.get_assembler();

  // V(0) against the exact cavity pi rs^2 [(h + rl) - (h^3 + rl^3)/(3 rl^2)].
  {
    const double rs = 0.025, rl = 0.090, h = 0.010;
    const double exact =
      M_PI * rs * rs * ((h + rl) - (h * h * h + rl * rl * rl) / (3 * rl * rl));
    VectorType zero = solid.get_solution(), r;
    solid.assemble(zero, 0.001, &r, nullptr);
    deallog << "V(0) = " << assembler.cavity_volumes()[0] * 1e6 << " mL, exact "
            << exact * 1e6 << " mL, relative error "
            << std::abs(assembler.cavity_volumes()[0] - exact) / exact
            << std::endl;
    // Flat faces (Finite element/Mapping degree = 1) cut the curved
    // endocardium: a smaller cavity, and a larger error.
    Scene flat_scene;
    flat_scene.read("scene.prm", {"Finite element/Mapping degree=1"});
    Solid flat(flat_scene);
    flat.setup();
    VectorType flat_zero = flat.get_solution(), flat_r;
    flat.assemble(flat_zero, 0.001, &flat_r, nullptr);
    const double V_flat = flat.get_assembler().cavity_volumes()[0];
    deallog << "flat faces: V(0) = " << V_flat * 1e6
            << " mL, below the curved one: "
            << (V_flat < assembler.cavity_volumes()[0] ? "yes" : "NO")
            << ", relative error " << std::abs(V_flat - exact) / exact
            << std::endl;
  }

  // A deformed state (displacements up to 0.5 mm) and a direction.
  VectorType                            &u = solid.get_solution();
  std::mt19937                           rng(3);
  std::uniform_real_distribution<double> uniform(-1, 1);
  for (auto &&value : u)
    value = 5e-4 * uniform(rng);
  VectorType direction = u;
  for (auto &&value : direction)
    value = 1e-3 * uniform(rng);

  const double p = 2000, t = 0.001;
  assembler.set_cavity_pressures({p});
  VectorType residual;
  solid.assemble(u, t, &residual, &solid.get_system_matrix());
  const VectorType gradient = assembler.cavity_volume_gradients()[0];
  VectorType       load     = gradient; // g = dR/dp_cav = -dV/du
  load *= -1.;
  VectorType Kd = u;
  solid.get_system_matrix().vmult(Kd, direction);

  const double h    = 1e-7;
  VectorType   plus = u, minus = u, r_plus, r_minus;
  plus.add(h, direction);
  minus.add(-h, direction);
  solid.assemble(plus, t, &r_plus, nullptr);
  solid.assemble(minus, t, &r_minus, nullptr);

  // V (about 1e-4 m^3) carries round-off of about 1e-20 m^3, and it is a
  // cubic polynomial of u: a larger step, whose truncation error is
  // O(h^2), for V.
  {
    const double h_V  = 1e-2;
    double       last = 0;
    for (const double scale : {1., 0.5})
      {
        VectorType a = u, b = u, r;
        a.add(scale * h_V, direction);
        b.add(-scale * h_V, direction);
        solid.assemble(a, t, &r, nullptr);
        const double V_a = assembler.cavity_volumes()[0];
        solid.assemble(b, t, &r, nullptr);
        const double V_b = assembler.cavity_volumes()[0];
        const double dV  = gradient * direction;
        const double error =
          std::abs((V_a - V_b) / (2 * scale * h_V) - dV) / std::abs(dV);
        deallog << "dV/du . d against differences, h = " << scale * h_V
                << ": relative error " << (error < 1e-6 ? "< 1e-6: yes" : "NO")
                << std::endl;
        if (scale < 1)
          deallog << "  error ratio for h halved (4 for O(h^2)): "
                  << last / error << std::endl;
        last = error;
      }
  }

  VectorType fd = r_plus;
  fd -= r_minus;
  fd /= 2 * h;
  fd -= Kd;
  const double K_error = fd.l2_norm() / Kd.l2_norm();
  deallog << "Jacobian against differences: relative error "
          << (K_error < 1e-6 ? "< 1e-6: yes" : "NO") << std::endl;

  // The cavity pressure's own share of the Jacobian, -p d2V/du2: the
  // Jacobians and residual differences at p and at 0, subtracted.
  {
    const double h_p = 1e-7;
    VectorType   a = u, b = u, R_a, R_b, R0_a, R0_b, K0d = u;
    a.add(h_p, direction);
    b.add(-h_p, direction);
    assembler.set_cavity_pressures({0});
    solid.assemble(u, t, &residual, &solid.get_system_matrix());
    solid.get_system_matrix().vmult(K0d, direction);
    solid.assemble(a, t, &R0_a, nullptr);
    solid.assemble(b, t, &R0_b, nullptr);
    assembler.set_cavity_pressures({p});
    solid.assemble(a, t, &R_a, nullptr);
    solid.assemble(b, t, &R_b, nullptr);
    VectorType pressure_part = Kd;
    pressure_part -= K0d;
    VectorType fd_part = R_a;
    fd_part -= R_b;
    fd_part -= R0_a;
    fd_part += R0_b;
    fd_part /= 2 * h_p;
    fd_part -= pressure_part;
    const double error = fd_part.l2_norm() / pressure_part.l2_norm();
    deallog << "-p d2V/du2 against differences: relative error "
            << (error < 1e-5 ? "< 1e-5: yes" : "NO") << std::endl;
  }

  const double dp = 1e-2;
  assembler.set_cavity_pressures({p + dp});
  solid.assemble(u, t, &r_plus, nullptr);
  assembler.set_cavity_pressures({p - dp});
  solid.assemble(u, t, &r_minus, nullptr);
  VectorType g_fd = r_plus;
  g_fd -= r_minus;
  g_fd /= 2 * dp;
  g_fd -= load;
  const double g_error = g_fd.l2_norm() / load.l2_norm();
  deallog << "dR/dp_cav against differences: relative error "
          << (g_error < 1e-8 ? "< 1e-8: yes" : "NO") << std::endl;
  deallog << "cavity DoFs with a border entry: "
          << (load.l2_norm() > 0 && gradient.l2_norm() > 0 ? "yes" : "NO")
          << std::endl;
}
