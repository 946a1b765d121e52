// The solution for ParaView: one VTU file per written step and a PVD
// index, with the displacement, the pressure and cell averages of the
// quadrature-point fields.
#ifndef sarcomere_output_vtu_output_h
#define sarcomere_output_vtu_output_h

#include <deal.II/dofs/dof_handler.h>
#include <deal.II/fe/fe_system.h>

#include <sarcomere/postprocessing/solver_access.h>

#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace sarcomere
{
  class VTUOutput
  {
  public:
    explicit VTUOutput(const SolverAccess &access);
    ~VTUOutput();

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
    const SolverAccess                         &access;
    std::vector<std::string>                    field_names;
    std::unique_ptr<FiniteElement<3>>           cell_data_fe; // DG0 fields
    DoFHandler<3>                               cell_data_dof_handler;
    std::vector<std::pair<double, std::string>> pvd_records;
  };
} // namespace sarcomere

#endif
