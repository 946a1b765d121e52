#include <deal.II/base/exceptions.h>

#include <sarcomere/io/field_file.h>
#include <sarcomere/mesh/mesh.h>
#include <sarcomere/utilities/input.h>

#include <cmath>
#include <string>

namespace sarcomere
{
  void
  MeshParameters::declare_parameters(ParameterHandler &prm)
  {
    prm.enter_subsection("Mesh");
    {
      prm.declare_entry("Type",
                        "box",
                        Patterns::Selection(
                          "box|box tetrahedra|gmsh|file|truncated ellipsoid"),
                        "box: hexahedra on [lower, upper corner]; box "
                        "tetrahedra: the same box, each hexahedron split into "
                        "5 tetrahedra; gmsh: read File name (ASCII .msh 2.2 or "
                        "4.x), physical surface tags become boundary ids; "
                        "file: read the hexahedra or tetrahedra of a .vtu or "
                        ".xdmf File name, boundary ids from the Boundary id "
                        "array of its faces, material ids from the Material "
                        "id array (doc/inputs.md); "
                        "truncated ellipsoid: the hexahedral left-ventricle "
                        "wall of Land et al. 2015 or of the 2025 "
                        "elastodynamics benchmark (endocardium 1, epicardium "
                        "2, base Ellipsoid base boundary id).");
      prm.declare_entry("Lower corner",
                        "0, 0, 0",
                        Patterns::List(Patterns::Double(), 3, 3),
                        "Box corner with the smallest coordinates [length "
                        "unit of the scene, e.g. mm].");
      prm.declare_entry("Upper corner",
                        "1, 1, 1",
                        Patterns::List(Patterns::Double(), 3, 3),
                        "Box corner with the largest coordinates [length "
                        "unit].");
      prm.declare_entry("Subdivisions",
                        "1, 1, 1",
                        Patterns::List(Patterns::Integer(1, 10000), 3, 3),
                        "Number of box cells in x, y, z [-].");
      prm.declare_entry("File name",
                        "",
                        Patterns::Anything(),
                        "Gmsh (Type = gmsh) or .vtu/.xdmf (Type = file) mesh "
                        "file, relative to the folder of the scene file.");
      prm.declare_entry("Boundary id array",
                        "boundary_id",
                        Patterns::Anything(),
                        "For Type = file: the cell-data array of the file's "
                        "boundary faces (triangles, quadrilaterals) that "
                        "holds their boundary ids; faces it does not list, "
                        "or all if the file has no such array, get id 0.");
      prm.declare_entry("Material id array",
                        "material_id",
                        Patterns::Anything(),
                        "For Type = file: the cell-data array that holds the "
                        "volume cells' material ids (0 if the file has no "
                        "such array).");
      prm.declare_entry("Global refinements",
                        "0",
                        Patterns::Integer(0, 8),
                        "Uniform refinements after the mesh is built [-].");
      prm.declare_entry("Distortion",
                        "0",
                        Patterns::Double(0, 0.4),
                        "Random displacement of interior vertices, as a "
                        "fraction of the local cell size (patch tests) [-].");
      prm.declare_entry("Ellipsoid long axis",
                        "z",
                        Patterns::Selection("x|y|z"),
                        "The long axis of the truncated ellipsoid, from the "
                        "apex (at minus the long radius) to the base: z "
                        "(Land et al. 2015) or x (the 2025 elastodynamics "
                        "benchmark; its short axes are then y and z).");
      prm.declare_entry("Ellipsoid endocardial radii",
                        "7, 17",
                        Patterns::List(Patterns::Double(0), 2, 2),
                        "Short and long radius of the endocardium [length "
                        "unit].");
      prm.declare_entry("Ellipsoid epicardial radii",
                        "10, 20",
                        Patterns::List(Patterns::Double(0), 2, 2),
                        "Short and long radius of the epicardium [length "
                        "unit].");
      prm.declare_entry("Ellipsoid base z",
                        "5",
                        Patterns::List(Patterns::Double(), 1, 2),
                        "Where the base truncates the ellipsoids, along the "
                        "long axis: one number, the height of the base plane; "
                        "two, the heights of the endocardial and the "
                        "epicardial rim of the base, which is the cone "
                        "between them (the 2025 benchmark: 26.470588235294116, "
                        "24.25 mm, i.e. 90 * 5/17 and 97 * 5/20) [length "
                        "unit].");
      prm.declare_entry("Ellipsoid base boundary id",
                        "0",
                        Patterns::Integer(0, 254),
                        "The boundary id of the base of the truncated "
                        "ellipsoid (3 in the mesh of the 2025 benchmark); the "
                        "endocardium is 1, the epicardium 2.");
      prm.declare_entry("Ellipsoid transmural cells",
                        "2",
                        Patterns::Integer(1, 64),
                        "Cells through the wall [-].");
      prm.declare_entry("Ellipsoid surface refinements",
                        "2",
                        Patterns::Integer(0, 6),
                        "Refinements along the wall only: 4 * 2^n cells "
                        "around the circumference [-].");
      prm.declare_entry(
        "Memory check",
        "warn",
        Patterns::Selection("warn|error|off"),
        "What to do when the estimated memory of the solve exceeds the "
        "memory (Memory limit, or the machine's): warn: one warning on "
        "stderr, and the run goes on (it may run out of memory); error: "
        "stop with an error before the mesh is refined; off: no check. "
        "The estimate is a lower bound for the whole job on one machine, "
        "cells x bytes per cell + MPI ranks x " +
          std::to_string(static_cast<int>(bytes_per_rank / 1e6)) +
          " MB: each rank holds its share of the cells and an overhead of "
          "its own (libraries, the mesh every rank holds). The cells are "
          "counted after Global refinements; bytes per cell: 100 kB for Q1 "
          "hexahedra and 800 kB for Q2 with Linear solver/Type = direct, a "
          "fifth of that otherwise, tetrahedra a sixth of the hexahedra's "
          "(doc/solvers.md).");
      prm.declare_entry("Memory limit",
                        "0",
                        Patterns::Double(0),
                        "The memory the estimate of Memory check is "
                        "compared with [GB]; 0: the physical memory of "
                        "the machine, or the limit of its control group "
                        "(container) if lower.");
      prm.declare_entry("Scaling",
                        "1",
                        Patterns::Double(0, Patterns::Double::max_double_value),
                        "Factor applied to all vertex coordinates [-].");
    }
    prm.leave_subsection();
  }

  void
  MeshParameters::parse_parameters(ParameterHandler  &prm,
                                   const std::string &scene_directory)
  {
    prm.enter_subsection("Mesh");
    {
      type             = prm.get("Type");
      const auto lower = Utilities::string_to_double(
        Utilities::split_string_list(prm.get("Lower corner")));
      const auto upper = Utilities::string_to_double(
        Utilities::split_string_list(prm.get("Upper corner")));
      const auto n = Utilities::string_to_int(
        Utilities::split_string_list(prm.get("Subdivisions")));
      for (unsigned int d = 0; d < 3; ++d)
        {
          lower_corner[d] = lower[d];
          upper_corner[d] = upper[d];
          AssertThrow(upper[d] > lower[d],
                      ExcMessage("Mesh/Upper corner must exceed Mesh/Lower "
                                 "corner in every coordinate."));
        }
      subdivisions.assign(n.begin(), n.end());
      file_name         = prm.get("File name");
      boundary_id_array = prm.get("Boundary id array");
      material_id_array = prm.get("Material id array");
      if (!file_name.empty())
        file_name = resolve_path(scene_directory, file_name);
      const std::string check = prm.get("Memory check");
      memory_check            = check == "error" ? MemoryCheck::error :
                                check == "off"   ? MemoryCheck::off :
                                                   MemoryCheck::warn;
      memory_limit            = prm.get_double("Memory limit") * 1e9;
      global_refinements      = prm.get_integer("Global refinements");
      distortion              = prm.get_double("Distortion");
      scaling                 = prm.get_double("Scaling");
      AssertThrow(scaling > 0, ExcMessage("Mesh/Scaling must be > 0."));
      const auto endo = Utilities::string_to_double(
        Utilities::split_string_list(prm.get("Ellipsoid endocardial radii")));
      const auto epi = Utilities::string_to_double(
        Utilities::split_string_list(prm.get("Ellipsoid epicardial radii")));
      ellipsoid.endo_short = endo[0];
      ellipsoid.endo_long  = endo[1];
      ellipsoid.epi_short  = epi[0];
      ellipsoid.epi_long   = epi[1];
      const auto base      = Utilities::string_to_double(
        Utilities::split_string_list(prm.get("Ellipsoid base z")));
      ellipsoid.base_z     = base[0];
      ellipsoid.epi_base_z = base.back();
      ellipsoid.long_axis  = prm.get("Ellipsoid long axis")[0] - 'x';
      ellipsoid.base_id    = prm.get_integer("Ellipsoid base boundary id");
      ellipsoid_transmural_cells =
        prm.get_integer("Ellipsoid transmural cells");
      ellipsoid_surface_refinements =
        prm.get_integer("Ellipsoid surface refinements");
      if (type == "truncated ellipsoid")
        {
          AssertThrow(ellipsoid.epi_short > ellipsoid.endo_short &&
                        ellipsoid.epi_long > ellipsoid.endo_long,
                      ExcMessage(
                        "Mesh/Ellipsoid epicardial radii must exceed the "
                        "endocardial radii."));
          AssertThrow(std::abs(ellipsoid.base_z) < ellipsoid.endo_long &&
                        std::abs(ellipsoid.epi_base_z) < ellipsoid.epi_long,
                      ExcMessage(
                        "Mesh/Ellipsoid base z must cut the endocardium and "
                        "the epicardium (heights below their long radii)."));
          AssertThrow(ellipsoid.base_id != ellipsoid.endocardium_id &&
                        ellipsoid.base_id != ellipsoid.epicardium_id,
                      ExcMessage("Mesh/Ellipsoid base boundary id must "
                                 "differ from the endocardium's (1) and the "
                                 "epicardium's (2)."));
          AssertThrow(scaling == 1 && distortion == 0,
                      ExcMessage(
                        "Mesh/Scaling and Mesh/Distortion would move the "
                        "ellipsoid off its exact surfaces: change the "
                        "Ellipsoid radii instead."));
        }
      AssertThrow((type != "gmsh" && type != "file") || !file_name.empty(),
                  ExcMessage("Mesh/File name is required with Mesh/Type = " +
                             type + "."));
      AssertThrow(type != "file" || is_field_file(file_name),
                  ExcMessage("Mesh/Type = file reads .vtu and .xdmf files; "
                             "Mesh/File name = " +
                             file_name +
                             " is neither (Gmsh files: Mesh/Type = gmsh)."));
    }
    prm.leave_subsection();
  }

  double
  MeshParameters::estimated_cells() const
  {
    const double refined = std::pow(8., global_refinements);
    if (type == "box" || type == "box tetrahedra")
      return double(subdivisions[0]) * subdivisions[1] * subdivisions[2] *
             (type == "box" ? 1 : 5) * refined;
    if (type == "truncated ellipsoid")
      return 5 * std::pow(4., ellipsoid_surface_refinements) *
             ellipsoid_transmural_cells * refined;
    return -1;
  }
} // namespace sarcomere
