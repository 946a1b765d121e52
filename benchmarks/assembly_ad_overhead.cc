// Cost of the automatic-differentiation tangent: assembly time per Newton
// iteration of compressible neo-Hooke with the Sacado tangent against the
// hand-coded one, on the same mesh and state, one thread.
//   build/benchmarks/assembly_ad_overhead [subdivisions] [degree]
#include <deal.II/base/mpi.h>
#include <deal.II/base/multithread_info.h>
#include <deal.II/base/timer.h>

#include <sarcomere/scene.h>
#include <sarcomere/solver/solid.h>

#include <cstdio>
#include <fstream>
#include <iostream>
#include <random>

using namespace sarcomere;

namespace
{
  struct Timing
  {
    double       jacobian;
    double       residual;
    unsigned int cells, dofs;
  };

  Timing
  time_assembly(const std::string &file,
                const std::string &tangent,
                const unsigned int repetitions)
  {
    Scene scene;
    scene.read(file, {"Materials/neo-Hooke/Tangent=" + tangent});
    Solid solid(scene);
    solid.setup();
    std::mt19937                           rng(1);
    std::uniform_real_distribution<double> uniform(-0.005, 0.005);
    for (auto &&value : solid.get_solution())
      value = uniform(rng);
    VectorType residual;
    Timer      timer;
    for (unsigned int i = 0; i < repetitions; ++i)
      solid.assemble(solid.get_solution(),
                     1.0,
                     &residual,
                     &solid.get_system_matrix());
    const double jacobian = timer.wall_time() / repetitions;
    timer.restart();
    for (unsigned int i = 0; i < repetitions; ++i)
      solid.assemble(solid.get_solution(), 1.0, &residual, nullptr);
    const double residual_time = timer.wall_time() / repetitions;
    return {jacobian,
            residual_time,
            solid.get_dof_handler().get_triangulation().n_active_cells(),
            static_cast<unsigned int>(solid.get_dof_handler().n_dofs())};
  }
} // namespace

int
main(int argc, char **argv)
{
  // The Trilinos linear algebra needs MPI.
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv);
  const unsigned int               n      = argc > 1 ? std::stoi(argv[1]) : 8;
  const unsigned int               degree = argc > 2 ? std::stoi(argv[2]) : 2;
  MultithreadInfo::set_thread_limit(1);
  const std::string file = "assembly_ad_overhead.prm";
  {
    std::ofstream prm(file);
    prm
      << "subsection Mesh\n set Subdivisions = " << n << ", " << n << ", " << n
      << "\nend\nsubsection Finite element\n set Polynomial degree = " << degree
      << "\nend\nsubsection Boundary conditions\n set Dirichlet = 0: xyz\nend\n"
      << "subsection Output\n set Print timing = false\nend\n";
  }
  const unsigned int repetitions = 5;
  const Timing       ad =
    time_assembly(file, "automatic differentiation", repetitions);
  const Timing hand = time_assembly(file, "hand-coded", repetitions);
  std::remove(file.c_str());

  std::printf(
    "neo-Hooke, Q%u hexahedra, %u cells, %u DoFs, 1 thread, mean of %u assemblies\n\n",
    degree,
    ad.cells,
    ad.dofs,
    repetitions);
  std::printf(
    "| tangent | Jacobian + residual [ms] | residual only [ms] |\n|---|---|---|\n");
  std::printf("| Sacado AD (SFad, 6 variables along C) | %.1f | %.1f |\n",
              1e3 * ad.jacobian,
              1e3 * ad.residual);
  std::printf("| hand-coded | %.1f | %.1f |\n",
              1e3 * hand.jacobian,
              1e3 * hand.residual);
  std::printf("| ratio AD / hand-coded | %.2f | %.2f |\n",
              ad.jacobian / hand.jacobian,
              ad.residual / hand.residual);
}
