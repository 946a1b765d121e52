// Meshes: the built-in box (hexahedra or tetrahedra), the truncated
// ellipsoid, Gmsh files and .vtu/.xdmf files. The entries are read in
// mesh_parameters.cc, the memory estimate is memory_estimate.cc, the file
// readers mesh_files.h and the cell check cell_check.h.
#ifndef sarcomere_mesh_mesh_h
#define sarcomere_mesh_mesh_h

#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/point.h>
#include <deal.II/grid/tria.h>

#include <sarcomere/mesh/truncated_ellipsoid.h>

#include <string>
#include <vector>

namespace sarcomere
{
  using namespace dealii;

  // What check_memory() does with a mesh whose estimate exceeds the
  // memory: Mesh/Memory check.
  enum class MemoryCheck
  {
    warn,  // a warning on stderr, once; the run goes on
    error, // an error naming the entry
    off    // no check
  };

  struct MeshParameters
  {
    std::string
             type; // box | box tetrahedra | gmsh | file | truncated ellipsoid
    Point<3> lower_corner;                       // box
    Point<3> upper_corner;                       // box
    std::vector<unsigned int> subdivisions;      // box, per direction
    std::string               file_name;         // gmsh, file: absolute
    std::string               boundary_id_array; // file: faces' boundary ids
    std::string               material_id_array; // file: cells' material ids
    unsigned int              global_refinements;
    double                    distortion; // random interior distortion
    double                    scaling;    // applied to vertex coordinates
    TruncatedEllipsoid        ellipsoid;  // truncated ellipsoid
    unsigned int              ellipsoid_transmural_cells;
    unsigned int              ellipsoid_surface_refinements;
    // Finite element/Polynomial degree, for the memory estimate of
    // check_memory(); 0 skips the check. Set by the scene.
    unsigned int finite_element_degree = 0;
    // Only the direct solver may be used (Linear solver/Type = direct): its
    // fill-in sets the memory estimate. Set by the scene.
    bool direct_solver = true;
    // The MPI ranks of the job, all counted on this machine (mpi_job_size()).
    // Set by the scene.
    unsigned int n_mpi_ranks  = 1;
    MemoryCheck  memory_check = MemoryCheck::warn; // Mesh/Memory check
    // Mesh/Memory limit [bytes]; 0: physical_memory().
    double memory_limit = 0;
    // The warning of check_memory() was printed (it is printed once).
    mutable bool memory_warning_printed = false;

    // The number of active cells the entries make (before the mesh is
    // built), or -1 for a Gmsh file, whose cells are known after reading.
    double
    estimated_cells() const;

    // Warns about (on stderr, once, from rank 0), or with Memory check =
    // error refuses, a mesh of `n_cells` active cells (tetrahedra if
    // `simplex`) whose solve cannot fit into the memory of this machine:
    // estimated_job_memory() above memory_limit or physical_memory(). The
    // message names `what`, where the cells come from, e.g.
    // "Mesh/Subdivisions = 10, 10, 10", the estimate and the memory.
    void
    check_memory(const double       n_cells,
                 const bool         simplex,
                 const std::string &what) const;

    // check_memory() for the cells of a generated mesh (estimated_cells()),
    // naming the entries that set their number; nothing for a Gmsh file.
    void
    check_memory() const;

    static void
    declare_parameters(ParameterHandler &prm);
    // `scene_directory` resolves relative file names.
    void
    parse_parameters(ParameterHandler &prm, const std::string &scene_directory);
  };

  // Box boundary ids: x=lower 0, x=upper 1, y=lower 2, y=upper 3, z=lower 4,
  // z=upper 5. Gmsh meshes take their boundary ids from physical surface tags,
  // .vtu/.xdmf meshes from the Boundary id array of their faces.
  // Truncated ellipsoid: base 0, endocardium 1, epicardium 2
  // (doc/geometry.md), with manifolds that keep refined and quadratic cells
  // on the exact surfaces.
  //
  // Every cell must have a positive Jacobian determinant of its linear
  // (Q1 or P1) map at its vertices and Gauss points: an inverted or twisted
  // cell of a Gmsh file, of the ellipsoid or after Mesh/Distortion is an
  // error naming the file or entry and the cell. A mesh too large for the
  // memory of the machine (MeshParameters::check_memory()) is warned about
  // or refused before it is refined.
  void
  make_mesh(const MeshParameters &parameters, Triangulation<3> &triangulation);

  // A lower bound of the memory per active cell of a solve [bytes]:
  // `degree` 1 or 2, hexahedra or tetrahedra (`simplex`), with a direct
  // solver or with the iterative one.
  double
  estimated_bytes_per_cell(const unsigned int degree,
                           const bool         simplex,
                           const bool         direct = true);

  // A lower bound of the memory of a whole job on one machine [bytes]:
  // each of its `n_ranks` ranks holds its share of the `n_cells` cells and
  // the per-rank overhead (the libraries, the replicated mesh),
  //   n_cells * estimated_bytes_per_cell() + n_ranks * bytes_per_rank.
  double
  estimated_job_memory(const double       n_cells,
                       const unsigned int n_ranks,
                       const unsigned int degree,
                       const bool         simplex,
                       const bool         direct = true);

  // The resident memory of one rank before its share of the mesh [bytes].
  constexpr double bytes_per_rank = 2e8;

  // The memory this process may use [bytes]: the physical memory, or the
  // control group's limit if lower.
  double
  physical_memory();
} // namespace sarcomere

#endif
