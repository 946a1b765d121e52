#include <deal.II/base/exceptions.h>

#include <deal.II/base/quadrature_lib.h>
#include <deal.II/fe/fe_q.h>
#include <deal.II/fe/fe_simplex_p.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/fe/mapping_fe.h>
#include <deal.II/fe/mapping_q.h>
#include <deal.II/grid/grid_generator.h>
#include <deal.II/grid/grid_in.h>
#include <deal.II/grid/grid_tools.h>

#include <sarcomere/io/field_file.h>
#include <sarcomere/mesh/mesh.h>
#include <sarcomere/utilities/input.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <memory>
#include <sstream>

#include <unistd.h>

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
                        "wall of Land et al. 2015 (base 0, endocardium 1, "
                        "epicardium 2).");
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
      prm.declare_entry("Ellipsoid endocardial radii",
                        "7, 17",
                        Patterns::List(Patterns::Double(0), 2, 2),
                        "Short (x, y) and long (z) radius of the endocardium "
                        "[length unit].");
      prm.declare_entry("Ellipsoid epicardial radii",
                        "10, 20",
                        Patterns::List(Patterns::Double(0), 2, 2),
                        "Short and long radius of the epicardium [length "
                        "unit].");
      prm.declare_entry("Ellipsoid base z",
                        "5",
                        Patterns::Double(),
                        "Height of the base plane that truncates the "
                        "ellipsoids [length unit].");
      prm.declare_entry("Ellipsoid transmural cells",
                        "2",
                        Patterns::Integer(1, 64),
                        "Cells through the wall [-].");
      prm.declare_entry("Ellipsoid surface refinements",
                        "2",
                        Patterns::Integer(0, 6),
                        "Refinements along the wall only: 4 * 2^n cells "
                        "around the circumference [-].");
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
      global_refinements = prm.get_integer("Global refinements");
      distortion         = prm.get_double("Distortion");
      scaling            = prm.get_double("Scaling");
      AssertThrow(scaling > 0, ExcMessage("Mesh/Scaling must be > 0."));
      const auto endo = Utilities::string_to_double(
        Utilities::split_string_list(prm.get("Ellipsoid endocardial radii")));
      const auto epi = Utilities::string_to_double(
        Utilities::split_string_list(prm.get("Ellipsoid epicardial radii")));
      ellipsoid.endo_short = endo[0];
      ellipsoid.endo_long  = endo[1];
      ellipsoid.epi_short  = epi[0];
      ellipsoid.epi_long   = epi[1];
      ellipsoid.base_z     = prm.get_double("Ellipsoid base z");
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
          AssertThrow(std::abs(ellipsoid.base_z) < ellipsoid.endo_long,
                      ExcMessage(
                        "Mesh/Ellipsoid base z must cut the endocardium "
                        "(|z| < its long radius)."));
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

  namespace
  {
    // Refuses a cell whose linear (Q1 or P1) map has a Jacobian determinant
    // that is not positive at one of its vertices, Gauss points or its
    // centre: the cell is inverted, twisted (a hexahedron with vertices out
    // of order) or degenerate, and a solve on it is meaningless. `source`
    // names the file or entry the cells come from, `numbering` how to find
    // the cell there.
    void
    check_cells(const Triangulation<3> &triangulation,
                const std::string      &source,
                const std::string      &numbering)
    {
      if (triangulation.n_active_cells() == 0)
        return;
      const bool simplex = triangulation.all_reference_cells_are_simplex();
      if (!simplex && !triangulation.all_reference_cells_are_hyper_cube())
        return; // mixed meshes are refused elsewhere
      std::unique_ptr<Mapping<3>>       mapping;
      std::unique_ptr<FiniteElement<3>> fe;
      std::vector<Point<3>>             points;
      if (simplex)
        {
          mapping = std::make_unique<MappingFE<3>>(FE_SimplexP<3>(1));
          fe      = std::make_unique<FE_SimplexP<3>>(1);
          points  = {Point<3>(0.25, 0.25, 0.25)}; // the P1 map is affine
        }
      else
        {
          mapping = std::make_unique<MappingQ<3>>(1);
          fe      = std::make_unique<FE_Q<3>>(1);
          points  = QTrapezoid<3>().get_points();
          const QGauss<3> gauss(2);
          points.insert(points.end(),
                        gauss.get_points().begin(),
                        gauss.get_points().end());
          points.emplace_back(0.5, 0.5, 0.5);
        }
      const Quadrature<3> quadrature(points,
                                     std::vector<double>(points.size(), 1.));
      FEValues<3>         values(*mapping, *fe, quadrature, update_jacobians);
      for (const auto &cell : triangulation.active_cell_iterators())
        {
          values.reinit(cell);
          const double h = cell->diameter();
          for (unsigned int q = 0; q < points.size(); ++q)
            {
              const double det = determinant(Tensor<2, 3>(values.jacobian(q)));
              if (det > 1e-12 * h * h * h)
                continue;
              std::ostringstream message;
              message << std::setprecision(6) << source << ": cell "
                      << cell->index() << numbering << " is "
                      << (det < 0 ? "inverted or twisted" : "degenerate")
                      << ": the Jacobian determinant of its "
                      << (simplex ? "linear" : "trilinear") << " map is " << det
                      << " at the reference point (" << points[q][0] << ", "
                      << points[q][1] << ", " << points[q][2]
                      << "), where it must be positive. Its vertices:";
              for (const unsigned int v : cell->vertex_indices())
                message << " (" << cell->vertex(v)[0] << ", "
                        << cell->vertex(v)[1] << ", " << cell->vertex(v)[2]
                        << ")";
              message << ".";
              AssertThrow(false, ExcMessage(message.str()));
            }
        }
    }

    // A sanity check of a Gmsh file before deal.II's reader sees it: the
    // format header, and node and element counts that are integers the file
    // can hold (a corrupt count would make the reader allocate without
    // bound). Throws a message naming the file.
    void
    check_msh_file(const std::string &file)
    {
      std::ifstream in(file);
      const auto    fail = [&](const std::string &what) {
        AssertThrow(false,
                    ExcMessage("The mesh file " + file +
                               " (Mesh/File name) is not a valid "
                                  "ASCII Gmsh file: " +
                               what + "."));
      };
      in.seekg(0, std::ios::end);
      const double size = in.tellg();
      in.seekg(0);
      std::string line;
      std::getline(in, line);
      if (Utilities::trim(line) != "$MeshFormat")
        fail("it does not start with $MeshFormat");
      double version = 0;
      int    binary  = -1;
      in >> version >> binary;
      if (!in || (version != 2.2 && !(version >= 4 && version < 5)))
        fail("unsupported format version (2.2 and 4.x are read)");
      if (binary != 0)
        fail("binary files are not supported, write ASCII");
      // Reads on to the line `marker`; false at the end of the file.
      const auto skip_to = [&](const std::string &marker) {
        while (std::getline(in, line))
          if (Utilities::trim(line) == marker)
            return true;
        return false;
      };
      for (const std::string section : {"$Nodes", "$Elements"})
        {
          in.clear();
          in.seekg(0);
          if (!skip_to(section))
            fail("it has no " + section + " section");
          std::getline(in, line);
          std::istringstream counts(line);
          std::vector<long>  numbers;
          std::string        word;
          while (counts >> word)
            {
              std::size_t used  = 0;
              long        value = -1;
              try
                {
                  value = std::stol(word, &used);
                }
              catch (...)
                {}
              if (used != word.size() || value < 0 || value > size)
                fail("the " + section + " header '" + Utilities::trim(line) +
                     "' is not a list of counts");
              numbers.push_back(value);
            }
          if (numbers.size() != (version < 3 ? 1u : 4u))
            fail("the " + section + " header '" + Utilities::trim(line) +
                 "' is malformed");
          const std::string end = "$End" + section.substr(1);
          if (!skip_to(end))
            fail("the " + section + " section is not closed by " + end);
        }
    }
  } // namespace

  namespace
  {
    // The volume cells of a .vtu or .xdmf file, with boundary ids from the
    // Boundary id array of its faces and material ids from the Material id
    // array of its volume cells.
    void
    read_mesh_file(const MeshParameters &parameters,
                   Triangulation<3>     &triangulation)
    {
      const FieldFile   file = read_field_file(parameters.file_name);
      const std::string named =
        "The mesh file " + parameters.file_name + " (Mesh/File name)";
      const auto integer_array = [&](const std::string &name,
                                     const std::string &entry) {
        const FieldArray *array = file.cell_array(name);
        if (array != nullptr)
          {
            AssertThrow(array->n_components == 1,
                        ExcMessage(named + ": its array '" + name + "' (" +
                                   entry + ") has " +
                                   std::to_string(array->n_components) +
                                   " components, 1 is needed."));
            for (std::size_t i = 0; i < array->values.size(); ++i)
              {
                const double v = array->values[i];
                AssertThrow(v == std::floor(v) && v >= -1 && v < 255,
                            ExcMessage(named + ": its array '" + name + "' (" +
                                       entry + ") holds " + std::to_string(v) +
                                       " at cell " + std::to_string(i) +
                                       ", not an id from 0 to 254 (or -1)."));
              }
          }
        return array;
      };
      const FieldArray *boundary_ids =
        integer_array(parameters.boundary_id_array, "Mesh/Boundary id array");
      const FieldArray *material_ids =
        integer_array(parameters.material_id_array, "Mesh/Material id array");

      // deal.II numbers the vertices of hexahedra and quadrilaterals
      // lexicographically, VTK and XDMF around the faces.
      const unsigned int       hex[8]  = {0, 1, 3, 2, 4, 5, 7, 6};
      const unsigned int       quad[4] = {0, 1, 3, 2};
      std::vector<CellData<3>> cells;
      SubCellData              faces;
      bool                     hexahedra = false, tetrahedra = false;
      for (std::size_t c = 0; c < file.cells.size(); ++c)
        {
          const auto        &points  = file.cells[c];
          const unsigned int corners = volume_cell_corners(file.cell_types[c]);
          if (corners > 0)
            {
              CellData<3> cell(corners);
              for (unsigned int v = 0; v < corners; ++v)
                cell.vertices[v] = points[corners == 8 ? hex[v] : v];
              cell.material_id = material_ids != nullptr ?
                                   static_cast<types::material_id>(
                                     std::max(0., material_ids->values[c])) :
                                   0;
              cells.push_back(cell);
              (corners == 8 ? hexahedra : tetrahedra) = true;
            }
          else if ((file.cell_types[c] == 9 || file.cell_types[c] == 5) &&
                   boundary_ids != nullptr && boundary_ids->values[c] >= 0)
            {
              const unsigned int n = file.cell_types[c] == 9 ? 4 : 3;
              CellData<2>        face(n);
              for (unsigned int v = 0; v < n; ++v)
                face.vertices[v] = points[n == 4 ? quad[v] : v];
              face.boundary_id =
                static_cast<types::boundary_id>(boundary_ids->values[c]);
              faces.boundary_quads.push_back(face);
            }
        }
      AssertThrow(!cells.empty(),
                  ExcMessage(named + " holds no volume cells (tetrahedra or "
                                     "hexahedra)."));
      AssertThrow(!(hexahedra && tetrahedra),
                  ExcMessage(named + " mixes hexahedra and tetrahedra, which "
                                     "is not supported."));
      std::vector<Point<3>> vertices = file.points;
      GridTools::delete_unused_vertices(vertices, cells, faces);
      if (hexahedra)
        GridTools::consistently_order_cells(cells);
      try
        {
          triangulation.create_triangulation(vertices, cells, faces);
        }
      catch (const ExceptionBase &exc)
        {
          AssertThrow(false,
                      ExcMessage(named + " does not make a valid mesh: " +
                                 error_message(exc)));
        }
    }
  } // namespace

  void
  make_mesh(const MeshParameters &parameters, Triangulation<3> &triangulation)
  {
    triangulation.clear();
    const double refined = std::pow(8., parameters.global_refinements);
    parameters.check_memory();
    if (parameters.type == "box")
      GridGenerator::subdivided_hyper_rectangle(triangulation,
                                                parameters.subdivisions,
                                                parameters.lower_corner,
                                                parameters.upper_corner,
                                                /*colorize=*/true);
    else if (parameters.type == "box tetrahedra")
      {
        GridGenerator::subdivided_hyper_rectangle_with_simplices(
          triangulation,
          parameters.subdivisions,
          parameters.lower_corner,
          parameters.upper_corner);
        // deal.II 9.4 does not colorize simplex boxes: set the ids of the
        // hexahedral box from the face centres.
        const Tensor<1, 3> size =
          parameters.upper_corner - parameters.lower_corner;
        for (const auto &face : triangulation.active_face_iterators())
          if (face->at_boundary())
            for (unsigned int d = 0; d < 3; ++d)
              {
                const double x = face->center()[d];
                if (std::abs(x - parameters.lower_corner[d]) < 1e-10 * size[d])
                  face->set_boundary_id(2 * d);
                else if (std::abs(x - parameters.upper_corner[d]) <
                         1e-10 * size[d])
                  face->set_boundary_id(2 * d + 1);
              }
      }
    else if (parameters.type == "truncated ellipsoid")
      {
        make_truncated_ellipsoid(triangulation,
                                 parameters.ellipsoid,
                                 parameters.ellipsoid_transmural_cells,
                                 parameters.ellipsoid_surface_refinements);
        check_cells(triangulation,
                    "The truncated ellipsoid of the Mesh subsection",
                    "");
      }
    else if (parameters.type == "file")
      {
        read_mesh_file(parameters, triangulation);
        check_cells(triangulation,
                    "The mesh file " + parameters.file_name +
                      " (Mesh/File name)",
                    " (volume cells counted from 0 in the order of the file)");
        parameters.check_memory(
          triangulation.n_active_cells() * refined,
          triangulation.all_reference_cells_are_simplex(),
          "The " + std::to_string(triangulation.n_active_cells()) +
            " cells of the mesh file " + parameters.file_name +
            " (Mesh/File name) and Mesh/Global refinements = " +
            std::to_string(parameters.global_refinements));
      }
    else
      {
        std::ifstream in(parameters.file_name);
        AssertThrow(in.good(),
                    ExcMessage("Cannot open the mesh file " +
                               parameters.file_name + " (Mesh/File name)."));
        check_msh_file(parameters.file_name);
        GridIn<3> grid_in(triangulation);
        try
          {
            grid_in.read_msh(in);
          }
        catch (const ExceptionBase &exc)
          {
            std::ostringstream info;
            exc.print_info(info);
            AssertThrow(false,
                        ExcMessage("Cannot read the Gmsh mesh file " +
                                   parameters.file_name + ": " + info.str()));
          }
        AssertThrow(triangulation.n_active_cells() > 0,
                    ExcMessage("The mesh file " + parameters.file_name +
                               " holds no volume cells."));
        AssertThrow(triangulation.all_reference_cells_are_hyper_cube() ||
                      triangulation.all_reference_cells_are_simplex(),
                    ExcMessage("The mesh file " + parameters.file_name +
                               " mixes hexahedra and tetrahedra, which is not "
                               "supported."));
        check_cells(
          triangulation,
          "The mesh file " + parameters.file_name + " (Mesh/File name)",
          " (volume elements counted from 0 in the order of the file)");
        parameters.check_memory(
          triangulation.n_active_cells() * refined,
          triangulation.all_reference_cells_are_simplex(),
          "The " + std::to_string(triangulation.n_active_cells()) +
            " cells of the mesh file " + parameters.file_name +
            " (Mesh/File name) and Mesh/Global refinements = " +
            std::to_string(parameters.global_refinements));
      }
    if (parameters.scaling != 1.0)
      GridTools::scale(parameters.scaling, triangulation);
    triangulation.refine_global(parameters.global_refinements);
    if (parameters.distortion > 0)
      {
        GridTools::distort_random(parameters.distortion,
                                  triangulation,
                                  /*keep_boundary=*/true,
                                  /*seed=*/42);
        check_cells(triangulation,
                    "Mesh/Distortion = " +
                      Utilities::to_string(parameters.distortion) +
                      " distorts the mesh too much",
                    " (active cells counted from 0)");
      }
  }
} // namespace sarcomere
