// Patch test: on a randomly distorted mesh, a homogeneous deformation
// x = F0 X prescribed on the whole boundary must be reproduced exactly in
// the interior (up to round-off), for hexahedra and tetrahedra, linear and
// quadratic elements, and every passive law.
#include <deal.II/base/quadrature_lib.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/numerics/vector_tools.h>

#include <sarcomere/scene.h>
#include <sarcomere/solver/solid.h>

#include <random>

#include "tests.h"

using namespace sarcomere;

void
check(const std::string &name, const std::string &settings)
{
  // F0 = [[1.1, 0.1, 0], [0, 0.95, 0.05], [0.02, 0, 1.05]]: det > 0, not
  // symmetric, with shear.
  write_file(
    "scene.prm",
    "subsection Mesh\n set Subdivisions = 3, 3, 3\n set Distortion = 0.25\n"
    "end\n"
    "subsection Boundary conditions\n set Dirichlet = 0: xyz; 1: xyz; 2: "
    "xyz; 3: xyz; 4: xyz; 5: xyz\n set Dirichlet displacement = "
    "t*(0.1*x + 0.1*y); t*(-0.05*y + 0.05*z); t*(0.02*x + 0.05*z)\nend\n"
    "subsection Fibres\n set Direction = 1; 1; 0\nend\n"
    "subsection Output\n set Print timing = false\nend\n" +
      settings);
  Scene scene;
  scene.read("scene.prm", {});
  Solid solid(scene);
  solid.setup();
  // Start Newton away from the solution: a random interior displacement.
  std::mt19937                           rng(3);
  std::uniform_real_distribution<double> uniform(-0.01, 0.01);
  for (auto &&value : solid.get_solution())
    value = uniform(rng);
  solid.get_zero_constraints().set_zero(solid.get_solution());
  solid.solution_changed();
  const NewtonReport report = solid.solve_time_step(1.0);

  Tensor<2, 3> F0_minus_I;
  F0_minus_I[0][0] = 0.1;
  F0_minus_I[0][1] = 0.1;
  F0_minus_I[1][1] = -0.05;
  F0_minus_I[1][2] = 0.05;
  F0_minus_I[2][0] = 0.02;
  F0_minus_I[2][2] = 0.05;

  // Largest deviation of the displacement gradient from F0 - I at the
  // Gauss points of every cell.
  const auto            &dof_handler = solid.get_dof_handler();
  const QGauss<3>        hex_quadrature(3);
  const QGaussSimplex<3> tet_quadrature(3);
  const bool             simplex =
    dof_handler.get_triangulation().all_reference_cells_are_simplex();
  FEValues<3>               fe_values(solid.get_mapping(),
                        dof_handler.get_fe(),
                        simplex ?
                                        static_cast<const Quadrature<3> &>(tet_quadrature) :
                                        static_cast<const Quadrature<3> &>(hex_quadrature),
                        update_values | update_gradients);
  std::vector<Tensor<2, 3>> grad_u(fe_values.n_quadrature_points);
  std::vector<double>       p(fe_values.n_quadrature_points);
  const bool                mixed = dof_handler.get_fe().n_components() > 3;
  double                    error = 0, pressure_error = 0;
  for (const auto &cell : dof_handler.active_cell_iterators())
    {
      fe_values.reinit(cell);
      fe_values[FEValuesExtractors::Vector(0)].get_function_gradients(
        solid.get_solution(), grad_u);
      for (const auto &g : grad_u)
        error = std::max(error, (g - F0_minus_I).norm());
      // The mixed penalty's pressure is U'(det F0) = kappa/2 (J - 1/J).
      if (mixed)
        {
          fe_values[FEValuesExtractors::Scalar(3)].get_function_values(
            solid.get_solution(), p);
          const double J = determinant(unit_symmetric_tensor<3>() + F0_minus_I);
          for (const double value : p)
            pressure_error =
              std::max(pressure_error,
                       std::abs(value - scene.materials.bulk_modulus / 2 *
                                          (J - 1 / J)));
        }
    }
  deallog << name << ": converged " << (report.converged ? "yes" : "NO")
          << ", Newton iterations " << report.iterations
          << ", max |grad u - (F0 - I)| = " << error
          << (error < 1e-10 ? "  (exact: yes)" : "  (exact: NO)") << std::endl;
  if (mixed)
    deallog << name << ": max |p - U'(det F0)| < 1e-10: "
            << (pressure_error < 1e-10 ? "yes" : "NO") << std::endl;
}

int
main()
{
  LogInitializer    log(2);
  const std::string neo_hooke =
    "subsection Materials\n subsection neo-Hooke\n  set Lame lambda = 3\n end\nend\n";
  const std::string guccione =
    "subsection Materials\n set Passive law = Guccione\n set Incompressibility = "
    "penalty\n set Bulk modulus = 20\nend\n";
  const std::string tets = "subsection Mesh\n set Type = box tetrahedra\nend\n";
  const std::string q1 =
    "subsection Finite element\n set Polynomial degree = 1\nend\n";
  check("neo-Hooke Q1 hexahedra", neo_hooke + q1);
  check("neo-Hooke Q2 hexahedra", neo_hooke);
  check("neo-Hooke P1 tetrahedra", neo_hooke + q1 + tets);
  check("neo-Hooke P2 tetrahedra", neo_hooke + tets);
  check("Guccione penalty Q2 hexahedra", guccione);
  check("Guccione penalty P2 tetrahedra", guccione + tets);
  const std::string mixed = replace_all(guccione, "penalty", "mixed penalty");
  check("Guccione mixed penalty Q2/Q1 hexahedra", mixed);
  check("Guccione mixed penalty P2/P1 tetrahedra", mixed + tets);
}
