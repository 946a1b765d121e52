// The solution for ParaView: one VTU file per written step (one piece per
// MPI rank and a PVTU record of them) and a PVD index. Point data: the
// displacement and the pressure. Cell data (VTK CellData, one value per
// cell, shared by the sub-cells a cell is written as): the averages over
// the cell of the quadrature-point fields. With Output/Deformed
// configuration, the points are moved by the displacement (doc/output.md).
// With the prolate helix fibres or sheets, the transmural coordinate d is
// point data too.
#ifndef sarcomere_output_vtu_output_h
#define sarcomere_output_vtu_output_h

#include <deal.II/dofs/dof_handler.h>
#include <deal.II/lac/vector.h>

#include <sarcomere/postprocessing/solver_access.h>

#include <string>
#include <utility>
#include <vector>

namespace sarcomere
{
  class VTUOutput
  {
  public:
    explicit VTUOutput(const SolverAccess &access);

    // Writes solution-NNNNN.vtu for the last accepted state and rewrites
    // solution.pvd.
    void
    write(const unsigned int step);

    // The (time, file) entries of solution.pvd, for checkpoints.
    const std::vector<std::pair<double, std::string>> &
    records() const
    {
      return pvd_records;
    }
    void
    set_records(const std::vector<std::pair<double, std::string>> &records)
    {
      pvd_records = records;
    }

  private:
    // A cell field: its name and number of components (1 or 3).
    struct CellField
    {
      std::string  name;
      unsigned int n_components;
    };

    const SolverAccess &access;
    // The transmural coordinate of the prolate helix rule (Fibres), as a
    // linear (Q1 or P1) field on the mesh; none without that rule.
    DoFHandler<3>                               linear_dof_handler;
    Vector<double>                              transmural;
    std::vector<CellField>                      fields;
    unsigned int                                n_values = 0; // per cell
    std::vector<std::pair<double, std::string>> pvd_records;

    // The cell averages of the fields, cell by cell (owned cells, in the
    // order of the written patches), n_values each.
    std::vector<double>
    cell_averages() const;
  };
} // namespace sarcomere

#endif
