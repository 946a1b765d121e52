#include <deal.II/base/mpi.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/numerics/data_out.h>

#include <sarcomere/materials/stress_response.h>
#include <sarcomere/output/vtu_output.h>
#include <sarcomere/utilities/output_file.h>

#include <iomanip>
#include <sstream>

namespace sarcomere
{
  namespace
  {
    // DataOut whose patches can be moved to the deformed configuration:
    // every written point x becomes x + u(x). The displacement is the first
    // three data vectors of each patch; with points_are_available the
    // coordinates of the patch points are its last three.
    class DeformableDataOut : public DataOut<3>
    {
    public:
      void
      move_by_displacement()
      {
        for (auto &patch : patches)
          {
            const unsigned int n_points = patch.data.n_cols();
            if (patch.points_are_available)
              {
                const unsigned int first = patch.data.n_rows() - 3;
                for (unsigned int j = 0; j < n_points; ++j)
                  for (unsigned int c = 0; c < 3; ++c)
                    patch.data(first + c, j) += patch.data(c, j);
              }
            // The corners: in a hexahedral patch the lexicographic points
            // (ix, iy, iz) with each index 0 or n; in a tetrahedral one the
            // first points.
            const bool         hypercube = patch.reference_cell.is_hyper_cube();
            const unsigned int n         = patch.n_subdivisions;
            for (unsigned int v = 0; v < patch.reference_cell.n_vertices(); ++v)
              {
                const unsigned int j =
                  hypercube ? (v & 1) * n + ((v >> 1) & 1) * n * (n + 1) +
                                ((v >> 2) & 1) * n * (n + 1) * (n + 1) :
                              v;
                for (unsigned int c = 0; c < 3; ++c)
                  patch.vertices[v][c] += patch.data(c, j);
              }
          }
      }
    };

    std::string
    attribute(const std::string &text,
              const std::string &tag,
              const std::string &name)
    {
      const auto start = text.find('<' + tag);
      AssertThrow(start != std::string::npos,
                  ExcInternalError("no <" + tag + "> in the VTU"));
      const auto end = text.find('>', start);
      const auto at  = text.find(name + "=\"", start);
      AssertThrow(at < end, ExcInternalError("no " + name + " in <" + tag));
      const auto begin = at + name.size() + 2;
      return text.substr(begin, text.find('"', begin) - begin);
    }
  } // namespace

  VTUOutput::VTUOutput(const SolverAccess &access)
    : access(access)
  {
    fields               = {{"fibre", 3},
                            {"sheet", 3},
                            {"J", 1},
                            {"fibre_strain", 1},
                            {"fibre_stress", 1},
                            {"active_stress", 1}};
    const ActiveLaw &law = *access.scene().active_law;
    for (unsigned int s = 0; s < law.n_output_states(); ++s)
      fields.push_back({law.state_names()[s], 1});
    for (const CellField &field : fields)
      n_values += field.n_components;

    // d of the prolate helix rule, as the quadrature points took it.
    const std::vector<double> &at_vertices =
      access.point_history().transmural_coordinate();
    if (!at_vertices.empty())
      {
        const Discretisation &d = access.discretisation();
        linear_dof_handler.reinit(d.triangulation);
        linear_dof_handler.distribute_dofs(*d.linear_fe);
        transmural.reinit(linear_dof_handler.n_dofs());
        for (const auto &cell : linear_dof_handler.active_cell_iterators())
          if (!cell->is_artificial())
            for (const unsigned int v : cell->vertex_indices())
              transmural[cell->vertex_dof_index(v, 0)] =
                at_vertices[cell->vertex_index(v)];
      }
  }

  // Volume averages over each cell: int f dV / int dV.
  std::vector<double>
  VTUOutput::cell_averages() const
  {
    const Scene              &scene = access.scene();
    const Discretisation     &d     = access.discretisation();
    const VectorType         &u     = access.solution();
    FEValues<3>               fe_values(*d.mapping,
                          *d.fe,
                          d.quadrature,
                          update_gradients | update_values | update_JxW_values);
    const unsigned int        n_q = d.quadrature.size();
    std::vector<Tensor<2, 3>> grad_u(n_q);
    std::vector<double>       p(n_q, 0.);
    std::vector<double>       result;
    std::vector<double>       average(n_values);
    for (const auto &cell : d.owned_cells())
      {
        fe_values.reinit(cell);
        fe_values[FEValuesExtractors::Vector(0)].get_function_gradients(u,
                                                                        grad_u);
        if (d.mixed())
          fe_values[FEValuesExtractors::Scalar(3)].get_function_values(u, p);
        PointHistory *const *points = access.point_history().cell_points(cell);
        std::fill(average.begin(), average.end(), 0.);
        double volume = 0;
        for (unsigned int q = 0; q < n_q; ++q)
          {
            const PointHistory &point = *points[q];
            const Tensor<2, 3>  F     = unit_symmetric_tensor<3>() + grad_u[q];
            const Tensor<1, 3> &fibre = point.frame.fibre;
            StressResponse      response;
            passive_response(
              scene.materials, F, p[q], point.frame, false, response);
            add_active_fibre_stress(
              F, fibre, point.active_stress, 0., false, response);
            const double JxW = fe_values.JxW(q);
            for (unsigned int c = 0; c < 3; ++c)
              {
                average[c] += fibre[c] * JxW;
                average[3 + c] += point.frame.sheet[c] * JxW;
              }
            average[6] += determinant(F) * JxW;
            average[7] += fibre_strain(F, fibre) * JxW;
            average[8] += fibre_cauchy_stress(F, response.P, fibre) * JxW;
            average[9] += point.active_stress * JxW;
            for (unsigned int s = 10; s < n_values; ++s)
              average[s] += point.state[s - 10] * JxW;
            volume += JxW;
          }
        for (const double value : average)
          result.push_back(value / volume);
      }
    return result;
  }

  void
  VTUOutput::write(const unsigned int step)
  {
    const Scene          &scene   = access.scene();
    const Discretisation &d       = access.discretisation();
    const MPI_Comm        comm    = d.mpi_communicator;
    const unsigned int    rank    = Utilities::MPI::this_mpi_process(comm);
    const unsigned int    n_ranks = Utilities::MPI::n_mpi_processes(comm);

    DeformableDataOut        data_out;
    std::vector<std::string> solution_names(3, "displacement");
    std::vector<DataComponentInterpretation::DataComponentInterpretation>
      interpretation(3,
                     DataComponentInterpretation::component_is_part_of_vector);
    if (d.mixed())
      {
        solution_names.emplace_back("pressure");
        interpretation.push_back(
          DataComponentInterpretation::component_is_scalar);
      }
    data_out.add_data_vector(d.dof_handler,
                             access.solution(),
                             solution_names,
                             interpretation);
    if (transmural.size() > 0)
      data_out.add_data_vector(linear_dof_handler,
                               transmural,
                               "transmural_coordinate");

    // Curved cells need the mapping in every cell, not only at the boundary
    // (deal.II's default), or shared faces of the written mesh do not match.
    const bool simplex = d.triangulation.all_reference_cells_are_simplex();
    DataOutBase::VtkFlags flags;
    flags.write_higher_order_cells = !simplex;
    data_out.set_flags(flags);
    data_out.build_patches(*d.mapping,
                           simplex ? 1 : scene.finite_element.degree,
                           DataOut<3>::curved_inner_cells);
    if (scene.output.deformed)
      data_out.move_by_displacement();

    // deal.II writes the points, the cells and the point data; the cell
    // averages follow as the <CellData> of the piece, one value per cell
    // of the mesh for each of the VTK cells it is written as (a patch with
    // subdivisions is several VTK cells). The patches are the owned cells
    // in the order of owned_cells().
    std::ostringstream vtu;
    data_out.write_vtu(vtu);
    std::string        text     = vtu.str();
    const auto         averages = cell_averages();
    const unsigned int n_cells  = averages.size() / n_values;
    const unsigned int n_vtk_cells =
      std::stoul(attribute(text, "Piece", "NumberOfCells"));
    AssertThrow(n_cells == data_out.get_patches().size() &&
                  (n_cells == 0 ? n_vtk_cells == 0 :
                                  n_vtk_cells % n_cells == 0),
                ExcInternalError("the VTU cells do not match the mesh cells"));
    const unsigned int per_cell = n_cells ? n_vtk_cells / n_cells : 1;
    std::ostringstream cell_data;
    cell_data << std::setprecision(10) << "    <CellData>\n";
    unsigned int offset = 0;
    for (const CellField &field : fields)
      {
        cell_data << "    <DataArray type=\"Float64\" Name=\"" << field.name
                  << "\" NumberOfComponents=\"" << field.n_components
                  << "\" format=\"ascii\">\n";
        for (unsigned int c = 0; c < n_cells; ++c)
          for (unsigned int k = 0; k < per_cell; ++k)
            {
              for (unsigned int i = 0; i < field.n_components; ++i)
                cell_data << averages[c * n_values + offset + i] << ' ';
              cell_data << '\n';
            }
        cell_data << "    </DataArray>\n";
        offset += field.n_components;
      }
    cell_data << "    </CellData>\n";
    const auto piece_end = text.find("</Piece>");
    AssertThrow(piece_end != std::string::npos,
                ExcInternalError("no </Piece> in the VTU"));
    text.insert(piece_end, cell_data.str());

    // Each file is complete or absent: a kill at any moment leaves the
    // previous solution.pvd and every file it names intact. With several
    // ranks each writes its piece and rank 0 the PVTU record of them.
    const std::string &directory = scene.output.directory;
    const std::string  base  = "solution-" + Utilities::int_to_string(step, 5);
    const auto         piece = [&](const unsigned int r) {
      return base + (n_ranks > 1 ? "." + Utilities::int_to_string(r, 4) : "") +
             ".vtu";
    };
    write_file_atomically(directory + "/" + piece(rank),
                          [&](std::ostream &out) { out << text; });
    std::string name = piece(0);
    if (n_ranks > 1)
      {
        name = base + ".pvtu";
        std::vector<std::string> pieces;
        for (unsigned int r = 0; r < n_ranks; ++r)
          pieces.push_back(piece(r));
        // The record names only pieces that exist.
        MPI_Barrier(comm);
        if (rank == 0)
          {
            std::ostringstream pvtu;
            data_out.write_pvtu_record(pvtu, pieces);
            std::string record   = pvtu.str();
            std::string declared = "    <PCellData>\n";
            for (const CellField &field : fields)
              declared += "      <PDataArray type=\"Float64\" Name=\"" +
                          field.name + "\" NumberOfComponents=\"" +
                          std::to_string(field.n_components) +
                          "\" format=\"ascii\"/>\n";
            declared += "    </PCellData>\n";
            const auto grid_end = record.find("</PUnstructuredGrid>");
            AssertThrow(grid_end != std::string::npos,
                        ExcInternalError("no </PUnstructuredGrid> in the "
                                         "PVTU"));
            record.insert(grid_end, declared);
            write_file_atomically(directory + "/" + name,
                                  [&](std::ostream &out) { out << record; });
          }
      }
    pvd_records.emplace_back(access.time(), name);
    if (rank == 0)
      write_file_atomically(directory + "/solution.pvd",
                            [&](std::ostream &out) {
                              DataOutBase::write_pvd_record(out, pvd_records);
                            });
  }
} // namespace sarcomere
