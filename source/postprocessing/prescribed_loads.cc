#include <deal.II/base/mpi.h>
#include <deal.II/fe/fe_values.h>

#include <sarcomere/postprocessing/prescribed_loads.h>
#include <sarcomere/utilities/input.h>

namespace sarcomere
{
  PrescribedLoads::PrescribedLoads(const SolverAccess &access)
    : Postprocessor(access)
  {
    const Scene &scene = access.scene();
    if (!scene.boundary_conditions.pressure_ids.empty())
      pressure = scene.boundary_conditions.make_pressure();
    tension = scene.active_law->prescribes_tension();
  }

  std::vector<StatisticsColumn>
  PrescribedLoads::columns() const
  {
    std::vector<StatisticsColumn> result;
    if (pressure)
      result.push_back({"applied_pressure",
                        Quantity::stress,
                        "the follower pressure of Boundary conditions/"
                        "Pressure at this time, averaged over the reference "
                        "area of the Pressure boundary ids"});
    if (tension)
      result.push_back({"prescribed_tension",
                        Quantity::stress,
                        "the active tension the active law prescribes at this "
                        "time (Ta or T_max s(t - Td)), averaged over the "
                        "quadrature points"});
    return result;
  }

  std::vector<double>
  PrescribedLoads::values() const
  {
    const Discretisation &d    = access.discretisation();
    const MPI_Comm        comm = d.mpi_communicator;
    const double          t    = access.time();
    std::vector<double>   result;
    if (pressure)
      {
        const auto     &ids = access.scene().boundary_conditions.pressure_ids;
        FEFaceValues<3> fe_face_values(*d.mapping,
                                       *d.fe,
                                       d.face_quadrature,
                                       update_quadrature_points |
                                         update_JxW_values);
        double          load = 0, area = 0;
        for (const auto &cell : d.owned_cells())
          for (const unsigned int f : cell->face_indices())
            if (cell->face(f)->at_boundary() &&
                ids.count(cell->face(f)->boundary_id()) != 0)
              {
                fe_face_values.reinit(cell, f);
                for (unsigned int q = 0; q < d.face_quadrature.size(); ++q)
                  {
                    load +=
                      pressure->value(fe_face_values.quadrature_point(q), t) *
                      fe_face_values.JxW(q);
                    area += fe_face_values.JxW(q);
                  }
              }
        result.push_back(Utilities::MPI::sum(load, comm) /
                         Utilities::MPI::sum(area, comm));
      }
    if (tension)
      {
        const ActiveLaw &law    = *access.scene().active_law;
        const auto      &points = access.point_history().all_points();
        double           sum    = 0;
        for (const PointHistory *point : points)
          sum += law.prescribed_tension(point->active, t);
        result.push_back(Utilities::MPI::sum(sum, comm) /
                         Utilities::MPI::sum(double(points.size()), comm));
      }
    return result;
  }
} // namespace sarcomere
