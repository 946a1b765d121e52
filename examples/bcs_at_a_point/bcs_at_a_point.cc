// One quadrature point through a heartbeat, outside the finite-element
// solver: the tissue is held at a fibre stretch of 1.05 while the electrical
// command (C1) of doc/bcs_time_discretisation.md depolarises it at Td = 0.1 s
// for APD = 0.3 s. The Bestel-Clement-Sorine law (B1)-(B3) gives the active
// fibre stress sigma1D, the Guccione law the passive stress; the table lists
// both every 50 ms.
#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/tensor.h>

#include <sarcomere/active_laws/bcs_law.h>
#include <sarcomere/materials/stress_response.h>

#include <cmath>
#include <cstdio>

using namespace dealii;
using namespace sarcomere;

int
main()
{
  // The law with its typical SI parameters (sigma0 = 125 kPa, krs = 20/s,
  // ...) and the second-order time scheme.
  const BCSParameters parameters;
  const BCSLaw        law(parameters, BCSTimeScheme::midpoint);
  // Td, APD and the heart period of this point [s].
  const BCSActivation activation{0.1, 0.3, 0.85};

  // The deformation: stretch 1.05 along the fibre f0 = x, isochoric.
  const double stretch = 1.05;
  Tensor<2, 3> F;
  F[0][0] = stretch;
  F[1][1] = F[2][2] = 1 / std::sqrt(stretch);
  const MaterialFrame frame{Tensor<1, 3>({1., 0., 0.}),
                            Tensor<1, 3>({0., 1., 0.}),
                            Tensor<1, 3>({0., 0., 1.})};
  const double        e1d = fibre_strain(F, frame.fibre); // (|F f0|^2 - 1)/2

  // The passive law is chosen and set the way a scene does it
  // (Materials/... entries, see doc/parameters.md): Guccione with the
  // parameters of Land et al. 2015 [Pa] and a volumetric penalty.
  ParameterHandler prm;
  Material::declare_parameters(prm);
  prm.parse_input_from_string("subsection Materials\n"
                              "  set Passive law = Guccione\n"
                              "  set Incompressibility = penalty\n"
                              "  set Bulk modulus = 1e6\n"
                              "  subsection Guccione\n"
                              "    set C = 2000\n"
                              "  end\n"
                              "end\n");
  Material material;
  material.parse_parameters(prm);
  // P of W at F (J = 1: the penalty adds nothing; a solver would add the
  // hydrostatic pressure that holds J = 1) and its Cauchy stress along F f0.
  StressResponse passive;
  passive_response(material, F, 0., frame, false, passive);
  const double passive_stress = fibre_cauchy_stress(F, passive.P, frame.fibre);

  // Start at rest, in equilibrium at this strain (kc = tau_c = 0), and step
  // in time; a solver would call update() at every Newton iterate and keep
  // the returned state only once the step is accepted.
  const double dt    = 1e-3; // [s]
  BCSState     state = law.initial_state(0., 0., e1d);
  std::printf("e1D = %.5f, passive fibre Cauchy stress = %.2f Pa\n",
              e1d,
              passive_stress);
  std::printf("%6s %12s %12s %10s\n", "t [s]", "sigma1D [Pa]", "kc [Pa]", "ec");
  for (unsigned int n = 1; n <= 800; ++n)
    {
      const BCSResponse response =
        law.update(state, e1d, (n - 1) * dt, n * dt, activation);
      state = response.state;
      if (n % 50 == 0)
        std::printf("%6.3f %12.2f %12.2f %10.6f\n",
                    n * dt,
                    response.stress,
                    state.stiffness,
                    state.contractile_strain);
    }
}
