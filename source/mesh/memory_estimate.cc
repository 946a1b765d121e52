#include <deal.II/base/exceptions.h>

#include <sarcomere/mesh/mesh.h>

#include <fstream>
#include <iomanip>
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
    // a mesh refused with them cannot fit.
    // Without fill-in (FGMRES and AMG) the Jacobian, the AMG hierarchy and
    // the quadrature-point history take about a fifth of that.
    const double hexahedron =
      (degree >= 2 ? 0.8e6 : 1.0e5) * (direct ? 1. : 0.2);
    return simplex ? hexahedron / 6 : hexahedron;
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
    if (finite_element_degree == 0)
      return;
    const double per_cell =
      estimated_bytes_per_cell(finite_element_degree, simplex, direct_solver);
    const double needed = n_cells * per_cell;
    const double memory = physical_memory();
    if (needed <= memory)
      return;
    std::ostringstream message;
    message << std::setprecision(3) << what << " make " << n_cells
            << (simplex ? " tetrahedra" : " hexahedra")
            << ": a solve with Finite element/Polynomial degree = "
            << finite_element_degree << " needs at least about "
            << per_cell / 1e3 << " kB per cell, " << needed / 1e9
            << " GB in all, but this machine has " << memory / 1e9
            << " GB of memory. Use a coarser mesh.";
    AssertThrow(false, ExcMessage(message.str()));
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
