// The stress and its tangent for every registered law: the automatic-
// differentiation tangent against finite differences (with and without the
// boundary terms) and the objectivity of the stress. Each section below was a
// test program of its own; its lines in the output carry its name.
#include <deal.II/base/symmetric_tensor.h>
#include <deal.II/lac/vector.h>

#include <sarcomere/materials/stress_response.h>
#include <sarcomere/scene.h>
#include <sarcomere/solver/solid.h>

#include <random>

#include "tests.h"

// The AD Jacobian of the global residual against central finite differences
// of the residual, dR/du d ~ (R(u + h d) - R(u - h d)) / 2h, for every
// passive law, both incompressibility treatments, hexahedra and tetrahedra,
// with follower pressure and an active fibre tension.
namespace tangent_finite_differences_check
{
  using namespace sarcomere;

  void
  check(const std::string &name,
        const std::string &settings,
        const std::string &mesh =
          "subsection Mesh\n set Subdivisions = 2, 2, 1\n set Upper corner = "
          "2, 1, 0.5\n set Distortion = 0.2\nend\n"
          "subsection Boundary conditions\n set Dirichlet = 0: xyz\n"
          " set Pressure boundary ids = 4, 3\n set Pressure = 0.3\nend\n")
  {
    write_file(
      "scene.prm",
      mesh +
        "subsection Fibres\n set Direction = 1; 0.5*x; 0.2\nend\n"
        "subsection Active law\n set Type = prescribed tension\n"
        " subsection prescribed tension\n  set Tension = 0.5 + 0.2*y\n end\nend\n"
        "subsection Output\n set Print timing = false\nend\n" +
        settings);
    Scene scene;
    scene.read("scene.prm", {});
    Solid solid(scene);
    solid.setup();

    // A smooth, finite deformation (about 10% strain) as the linearisation
    // point.
    VectorType                            &u = solid.get_solution();
    std::mt19937                           rng(1);
    std::uniform_real_distribution<double> uniform(-1, 1);
    for (auto &&value : u)
      value = 0.05 * uniform(rng);
    solid.get_zero_constraints().set_zero(u);

    VectorType direction = u;
    for (auto &&value : direction)
      value = uniform(rng);
    solid.get_zero_constraints().set_zero(direction);

    VectorType residual;
    solid.assemble(u, 1.0, &residual, &solid.get_system_matrix());
    VectorType Kd = u;
    solid.get_system_matrix().vmult(Kd, direction);

    const double h    = 1e-6;
    VectorType   plus = u, minus = u, r_plus, r_minus;
    plus.add(h, direction);
    minus.add(-h, direction);
    solid.assemble(plus, 1.0, &r_plus, nullptr);
    solid.assemble(minus, 1.0, &r_minus, nullptr);
    VectorType fd = r_plus;
    fd -= r_minus;
    fd /= 2 * h;
    fd -= Kd;
    const double relative = fd.l2_norm() / Kd.l2_norm();
    deallog << name << ": DoFs " << u.size()
            << ", |K d - FD| / |K d| = " << relative
            << (relative < 1e-6 ? "  (< 1e-6: yes)" : "  (< 1e-6: NO)")
            << std::endl;
  }

  void
  run()
  {
    deallog.precision(2);
    const std::string neo_hooke =
      "subsection Materials\n set Passive law = neo-Hooke\n set Incompressibility = "
      "none\n subsection neo-Hooke\n  set Shear modulus = 1\n  set Lame lambda = 5\n end\nend\n";
    const std::string guccione_exact =
      "subsection Materials\n set Passive law = Guccione\n set Incompressibility = "
      "exact\nend\n";
    const std::string guccione_penalty =
      "subsection Materials\n set Passive law = Guccione\n set Incompressibility = "
      "penalty\n set Bulk modulus = 50\nend\n";
    const std::string tets =
      "subsection Mesh\n set Type = box tetrahedra\nend\n";
    const std::string q1 =
      "subsection Finite element\n set Polynomial degree = 1\nend\n";
    check("neo-Hooke Q2 hexahedra", neo_hooke);
    check(
      "neo-Hooke Q1 hexahedra, hand-coded tangent",
      neo_hooke + q1 +
        "subsection Materials\n subsection neo-Hooke\n  set Tangent = hand-coded\n end\nend\n");
    check("Guccione Q2/Q1 hexahedra", guccione_exact);
    // The mixed penalty with kappa near the stiffness of the law, so that
    // the pressure-pressure block -1/U''(J_p) weighs in K d.
    check(
      "Guccione Q2/Q1 hexahedra, mixed penalty",
      "subsection Materials\n set Passive law = Guccione\n"
      " set Incompressibility = mixed penalty\n set Bulk modulus = 5\nend\n");
    check("Guccione Q1 hexahedra, penalty", guccione_penalty + q1);
    check("Guccione P2/P1 tetrahedra", guccione_exact + tets);
    check("Guccione P2 tetrahedra, penalty", guccione_penalty + tets);
    const std::string ellipsoid =
      "subsection Mesh\n set Type = truncated ellipsoid\n set Ellipsoid transmural cells = 1\n"
      " set Ellipsoid surface refinements = 1\nend\n"
      "subsection Boundary conditions\n set Dirichlet = 0: xyz\n"
      " set Pressure boundary ids = 1\n set Pressure = 3\nend\n";
    check("Guccione Q2/Q1 truncated ellipsoid, endocardial pressure",
          guccione_exact,
          ellipsoid);
    const std::string holzapfel_ogden =
      "subsection Fibres\n set Source = ellipsoid helix\n"
      " set Sheet source = ellipsoid transmural\nend\n"
      "subsection Materials\n set Passive law = Holzapfel-Ogden\n";
    check("Holzapfel-Ogden Q2/Q1 truncated ellipsoid, helix fibres, "
          "transmural sheets",
          holzapfel_ogden + " set Incompressibility = exact\nend\n",
          ellipsoid);
    check("Holzapfel-Ogden Q2/Q1 truncated ellipsoid, mixed penalty",
          holzapfel_ogden + " set Incompressibility = mixed penalty\n"
                            " set Bulk modulus = 200\nend\n",
          ellipsoid);
    check("Holzapfel-Ogden Q2 truncated ellipsoid, penalty",
          holzapfel_ogden +
            " set Incompressibility = penalty\n set Bulk modulus = 1e4\nend\n",
          ellipsoid);
    // No Dirichlet boundary: spring-dashpot supports on the epicardium
    // (normal) and the base (all directions) hold the ellipsoid.
    const std::string supports =
      "subsection Mesh\n set Type = truncated ellipsoid\n set Ellipsoid transmural cells = 1\n"
      " set Ellipsoid surface refinements = 1\nend\n"
      "subsection Boundary conditions\n set Pressure boundary ids = 1\n set Pressure = 3\n"
      " set Robin normal boundary ids = 2\n set Robin normal stiffness = 4\n"
      " set Robin normal damping = 0.5\n set Robin boundary ids = 0\n"
      " set Robin stiffness = 2\n set Robin damping = 1\nend\n";
    check("Guccione Q2 truncated ellipsoid, spring-dashpot supports, penalty",
          guccione_penalty,
          supports);
  }
} // namespace tangent_finite_differences_check

// The global Jacobian with the BCS law active against central finite
// differences of the residual, on a beam through which an activation front
// runs (points before, at and after Td in the same step), for both time
// schemes and with a rigid series element, after a few accepted steps (so
// that kc, tau_c and the strain history are not zero).
namespace tangent_finite_differences_bcs_check
{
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

  void
  run()
  {
    deallog.precision(2);
    check("BCS mid-point", {});
    check("BCS backward Euler", {"Active law/BCS/Time scheme=backward Euler"});
    check("BCS rigid series element", {"Active law/BCS/Series element=false"});
    // The inertia, the viscous stress and the dashpots of the dynamic
    // schemes (doc/elastodynamics.md, eqs. D.2-D.8), after eight steps.
    const std::vector<std::string> dynamic = {
      "Materials/Density=1000",
      "Materials/Viscosity=100",
      "Time integration/Initial velocity=0; 0; 0.1*x",
      "Boundary conditions/Robin normal boundary ids=1",
      "Boundary conditions/Robin normal stiffness=1e5",
      "Boundary conditions/Robin normal damping=5e3"};
    for (const std::string scheme : {"generalized-alpha", "newmark", "bdf2"})
      {
        std::vector<std::string> settings = dynamic;
        settings.push_back("Time integration/Scheme=" + scheme);
        check("BCS, " + scheme + ", inertia, viscosity, dashpots", settings);
      }
  }
} // namespace tangent_finite_differences_bcs_check

// Quadrature-point kernels: objectivity of the stress, P(QF) = Q P(F) and
// A(QF) = Q A(F) Q for a rotation Q; the AD stress and tangent against the
// hand-coded neo-Hooke formulas; the tangent against central differences
// of the stress.
namespace stress_objectivity_check
{
  using namespace sarcomere;

  Tensor<2, 3>
  rotation(const double angle, Tensor<1, 3> axis)
  {
    axis /= axis.norm();
    Tensor<2, 3> K;
    Tensor<2, 3> R = unit_symmetric_tensor<3>();
    K[0][1]        = -axis[2];
    K[0][2]        = axis[1];
    K[1][0]        = axis[2];
    K[1][2]        = -axis[0];
    K[2][0]        = -axis[1];
    K[2][1]        = axis[0];
    R += std::sin(angle) * K + (1 - std::cos(angle)) * K * K;
    return R;
  }

  // A material from its .prm entries, as a scene would read it.
  Material
  material(const std::string &law, const std::string &incompressibility)
  {
    ParameterHandler prm;
    Material::declare_parameters(prm);
    prm.parse_input_from_string(
      "subsection Materials\n set Passive law = " + law +
      "\n set Incompressibility = " + incompressibility +
      "\n set Bulk modulus = 30\n"
      " subsection neo-Hooke\n  set Shear modulus = 1.5\n"
      "  set Lame lambda = 4\n end\n"
      " subsection Guccione\n  set C = 2\n  set bf = 8\n"
      "  set bt = 2\n  set bfs = 4\n end\nend\n");
    Material m;
    m.parse_parameters(prm);
    return m;
  }

  MaterialFrame
  frame(const Tensor<1, 3> &f)
  {
    return {f, Tensor<1, 3>({-f[1], f[0], 0.}), Tensor<1, 3>({0., 0., 1.})};
  }

  StressResponse
  response(const Material &p, const Tensor<2, 3> &F, const Tensor<1, 3> &f)
  {
    StressResponse r;
    passive_response(p, F, 0.7, frame(f), true, r);
    // A strain-dependent active stress sigma = 0.9 + 0.3 e1D.
    add_active_fibre_stress(F, f, 0.9 + 0.3 * fibre_strain(F, f), 0.3, true, r);
    return r;
  }

  void
  run()
  {
    deallog.precision(2);
    Tensor<2, 3> F;
    F[0][0] = 1.1;
    F[0][1] = 0.2;
    F[0][2] = -0.05;
    F[1][0] = 0.03;
    F[1][1] = 0.9;
    F[1][2] = 0.1;
    F[2][0] = -0.1;
    F[2][1] = 0.04;
    F[2][2] = 1.05;
    Tensor<1, 3>       fibre({0.6, 0.8, 0.0});
    const Tensor<2, 3> Q = rotation(0.7, Tensor<1, 3>({1., 2., 3.}));

    const std::pair<std::string, Material> laws[] = {
      {"neo-Hooke", material("neo-Hooke", "none")},
      {"neo-Hooke + penalty", material("neo-Hooke", "penalty")},
      {"Guccione + penalty", material("Guccione", "penalty")},
      {"Guccione + pressure", material("Guccione", "exact")},
      {"Holzapfel-Ogden + penalty", material("Holzapfel-Ogden", "penalty")},
      {"Holzapfel-Ogden + pressure", material("Holzapfel-Ogden", "exact")},
      {"Holzapfel-Ogden + mixed penalty",
       material("Holzapfel-Ogden", "mixed penalty")}};
    for (const auto &[name, p] : laws)
      {
        const StressResponse r  = response(p, F, fibre);
        const StressResponse rq = response(p, Q * F, fibre);
        // Objectivity: P(QF) = Q P(F), A(QF)_iJkL = Q_ia Q_kb A(F)_aJbL.
        double stress_error  = (rq.P - Q * r.P).norm() / r.P.norm();
        double tangent_error = 0;
        for (unsigned int i = 0; i < 3; ++i)
          for (unsigned int J = 0; J < 3; ++J)
            for (unsigned int k = 0; k < 3; ++k)
              for (unsigned int L = 0; L < 3; ++L)
                {
                  double rotated = 0;
                  for (unsigned int a = 0; a < 3; ++a)
                    for (unsigned int b = 0; b < 3; ++b)
                      rotated += Q[i][a] * Q[k][b] * r.A[a][J][b][L];
                  tangent_error =
                    std::max(tangent_error,
                             std::abs(rq.A[i][J][k][L] - rotated));
                }
        // Tangent against central differences of P.
        const double h        = 1e-6;
        double       fd_error = 0;
        for (unsigned int k = 0; k < 3; ++k)
          for (unsigned int L = 0; L < 3; ++L)
            {
              Tensor<2, 3> Fp = F, Fm = F;
              Fp[k][L] += h;
              Fm[k][L] -= h;
              const Tensor<2, 3> dP =
                (response(p, Fp, fibre).P - response(p, Fm, fibre).P) / (2 * h);
              for (unsigned int i = 0; i < 3; ++i)
                for (unsigned int J = 0; J < 3; ++J)
                  fd_error =
                    std::max(fd_error, std::abs(dP[i][J] - r.A[i][J][k][L]));
            }
        fd_error /= r.A.norm();
        deallog << name << ": objectivity of P " << stress_error << ", of A "
                << tangent_error / r.A.norm() << "; A vs FD " << fd_error
                << (std::max({stress_error, tangent_error, fd_error}) < 1e-6 ?
                      "  (ok)" :
                      "  (FAILED)")
                << std::endl;
      }

    // AD against the hand-coded neo-Hooke stress and tangent.
    const Material p = material("neo-Hooke", "none");
    StressResponse ad, hand;
    passive_response(p, F, 0, frame(fibre), true, ad);
    neo_hooke_response_hand_coded(1.5, 4, F, true, hand);
    const double dP = (ad.P - hand.P).norm() / hand.P.norm();
    const double dA = (ad.A - hand.A).norm() / hand.A.norm();
    deallog << "neo-Hooke AD vs hand-coded: P " << dP << ", A " << dA
            << (std::max(dP, dA) < 1e-13 ? "  (agree to round-off)" :
                                           "  (DIFFER)")
            << std::endl;

    // The fibre stress at F = I with an active tension T is T.
    StressResponse rest;
    passive_response(
      p, unit_symmetric_tensor<3>(), 0, frame(fibre), false, rest);
    add_active_fibre_stress(
      unit_symmetric_tensor<3>(), fibre, 2.5, 0, false, rest);
    deallog << "fibre Cauchy stress at F = I with tension 2.5: "
            << fibre_cauchy_stress(unit_symmetric_tensor<3>(), rest.P, fibre)
            << std::endl;
  }
} // namespace stress_objectivity_check

int
main()
{
  LogInitializer log(6);
  deallog.push("tangent_finite_differences");
  tangent_finite_differences_check::run();
  deallog.pop();
  deallog.push("tangent_finite_differences_bcs");
  tangent_finite_differences_bcs_check::run();
  deallog.pop();
  deallog.push("stress_objectivity");
  stress_objectivity_check::run();
  deallog.pop();
}
