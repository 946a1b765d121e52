#include <deal.II/base/exceptions.h>

#include <sarcomere/mesh/mesh.h>
#include <sarcomere/utilities/mpi_job.h>

#include <fstream>
#include <iomanip>
#include <iostream>
#include <sstream>

#include <unistd.h>

namespace sarcomere
{
  namespace
  {
    // The entries that set the size of a generated mesh, with their values.
    std::string
    size_entries(const MeshParameters &parameters)
    {
      std::string entries;
      if (parameters.type == "truncated ellipsoid")
        entries = "Mesh/Ellipsoid transmural cells = " +
                  std::to_string(parameters.ellipsoid_transmural_cells) +
                  ", Mesh/Ellipsoid surface refinements = " +
                  std::to_string(parameters.ellipsoid_surface_refinements);
      else
        entries =
          "Mesh/Subdivisions = " + std::to_string(parameters.subdivisions[0]) +
          ", " + std::to_string(parameters.subdivisions[1]) + ", " +
          std::to_string(parameters.subdivisions[2]);
      return entries + " and Mesh/Global refinements = " +
             std::to_string(parameters.global_refinements);
    }

  } // namespace

  double
  estimated_bytes_per_cell(const unsigned int degree,
                           const bool         simplex,
                           const bool         direct)
  {
    // Peak resident memory of one-step box runs (UMFPACK, deal.II 9.4,
    // Release): Q1 hexahedra 0.49 GB for 4096 cells and 1.97 GB for 13824
    // cells, i.e. 107 and 143 kB per cell after a 50 MB base; Q2/Q1
    // hexahedra 0.62 GB for 512 cells, 1.1 MB per cell; Q2 without the
    // pressure 0.9 MB per cell; tetrahedra, five per box cell over the same
    // vertices, about a sixth of that per cell. The fill-in of the direct
    // solver grows faster than the number of cells, so these per-cell
    // figures, taken from small runs, are lower bounds for larger meshes:
    // a mesh warned about with them cannot fit.
    // Without fill-in (FGMRES and AMG) the Jacobian, the AMG hierarchy and
    // the quadrature-point history take about a fifth of that.
    const double hexahedron =
      (degree >= 2 ? 0.8e6 : 1.0e5) * (direct ? 1. : 0.2);
    return simplex ? hexahedron / 6 : hexahedron;
  }

  double
  estimated_job_memory(const double       n_cells,
                       const unsigned int n_ranks,
                       const unsigned int degree,
                       const bool         simplex,
                       const bool         direct)
  {
    // Each rank: n_cells / n_ranks cells and its overhead. A rank's peak
    // resident memory on a 2-cell box is 180 MB, with 1 and with 2 ranks
    // (mostly libraries, which ranks on one machine share); on larger
    // meshes it grows with the mesh and the ghost cells that every rank
    // holds (2 ranks took 2.5 GB more than 1 at 1.1M DoFs,
    // doc/performance.md).
    return n_cells * estimated_bytes_per_cell(degree, simplex, direct) +
           n_ranks * bytes_per_rank;
  }

  double
  physical_memory()
  {
    double memory =
      double(sysconf(_SC_PHYS_PAGES)) * double(sysconf(_SC_PAGE_SIZE));
    // A container's limit (cgroup v2, then v1), if there is one and it is
    // lower.
    for (const char *file : {"/sys/fs/cgroup/memory.max",
                             "/sys/fs/cgroup/memory/memory.limit_in_bytes"})
      {
        std::ifstream in(file);
        double        limit = 0;
        if (in >> limit && limit > 0 && limit < memory)
          memory = limit;
      }
    return memory;
  }

  void
  MeshParameters::check_memory(const double       n_cells,
                               const bool         simplex,
                               const std::string &what) const
  {
    if (finite_element_degree == 0 || memory_check == MemoryCheck::off)
      return;
    const double per_cell =
      estimated_bytes_per_cell(finite_element_degree, simplex, direct_solver);
    const double needed = estimated_job_memory(
      n_cells, n_mpi_ranks, finite_element_degree, simplex, direct_solver);
    const double memory = memory_limit > 0 ? memory_limit : physical_memory();
    if (needed <= memory)
      return;
    std::ostringstream message;
    message << std::setprecision(3) << what << " make " << n_cells
            << (simplex ? " tetrahedra" : " hexahedra")
            << ": a solve with Finite element/Polynomial degree = "
            << finite_element_degree << " on " << n_mpi_ranks << " MPI rank"
            << (n_mpi_ranks == 1 ? "" : "s") << " needs at least about "
            << needed / 1e9 << " GB (" << per_cell / 1e3 << " kB per cell and "
            << bytes_per_rank / 1e6 << " MB per rank), but "
            << (memory_limit > 0 ? "Mesh/Memory limit is " :
                                   "this machine has ")
            << memory / 1e9 << " GB";
    if (memory_check == MemoryCheck::error)
      AssertThrow(false,
                  ExcMessage(message.str() +
                             ". Use a coarser mesh, or set Mesh/Memory check "
                             "= warn (now error) to run anyway."));
    // Once per scene (the scene and make_mesh() both check a generated
    // mesh), and once per job.
    if (!memory_warning_printed && mpi_job_rank() == 0)
      std::cerr << "sarcomere: warning: " << message.str()
                << ". The run goes on and may run out of memory "
                   "(Mesh/Memory check = error stops it, off silences "
                   "this)."
                << std::endl;
    memory_warning_printed = true;
  }

  void
  MeshParameters::check_memory() const
  {
    if (estimated_cells() >= 0)
      check_memory(estimated_cells(),
                   type == "box tetrahedra",
                   size_entries(*this));
  }
} // namespace sarcomere
