#include <deal.II/base/mpi.h>
#include <deal.II/fe/fe_values.h>

#include <sarcomere/postprocessing/cavity_volume.h>
#include <sarcomere/solver/cell_tangent.h>

namespace sarcomere
{
  std::vector<double>
  measure_cavity_volumes(const Discretisation      &d,
                         const VectorType          &u,
                         const std::vector<Cavity> &cavities)
  {
    std::vector<double> volumes(cavities.size(), 0.);
    if (cavities.empty())
      return volumes;
    FEFaceValues<3>           fe_face_values(*d.mapping,
                                   *d.fe,
                                   d.face_quadrature,
                                   update_values | update_gradients |
                                     update_normal_vectors | update_JxW_values |
                                     update_quadrature_points);
    const unsigned int        n_q = d.face_quadrature.size();
    std::vector<Tensor<2, 3>> grad_u(n_q);
    std::vector<Tensor<1, 3>> u_values(n_q);
    const CellTangent         shape_functions(*d.fe); // the component table
    const FEValuesExtractors::Vector displacement(first_u_component);
    for (const auto &cell : d.owned_cells())
      if (cell->at_boundary())
        for (const unsigned int f : cell->face_indices())
          if (cell->face(f)->at_boundary())
            for (unsigned int k = 0; k < cavities.size(); ++k)
              if (cavities[k].boundary_ids.count(cell->face(f)->boundary_id()))
                {
                  fe_face_values.reinit(cell, f);
                  fe_face_values[displacement].get_function_gradients(u,
                                                                      grad_u);
                  fe_face_values[displacement].get_function_values(u, u_values);
                  volumes[k] +=
                    add_cavity_face(fe_face_values,
                                    u_values,
                                    grad_u,
                                    shape_functions.components(),
                                    shape_functions.displacement_dofs(),
                                    cavities[k].base_point);
                }
    for (double &volume : volumes)
      volume = Utilities::MPI::sum(volume, d.mpi_communicator);
    return volumes;
  }

  std::vector<StatisticsColumn>
  CavityStatistics::columns() const
  {
    std::vector<StatisticsColumn> columns;
    const auto                   &cavities = access.scene().cavities;
    for (unsigned int k = 0; k < cavities.size(); ++k)
      {
        if (k < access.cavity_pressures().size())
          columns.push_back({cavities[k].name + "_pressure",
                             Quantity::stress,
                             "pressure of the cavity '" + cavities[k].name +
                               "' (an unknown of the coupling)"});
        columns.push_back({cavities[k].name + "_volume",
                           Quantity::volume,
                           "volume enclosed by the wall of the cavity '" +
                             cavities[k].name +
                             "' (Cavities/Boundary ids) and the plane "
                             "through its base point, deformed"});
      }
    return columns;
  }

  std::vector<double>
  CavityStatistics::values() const
  {
    std::vector<double> values;
    for (unsigned int k = 0; k < access.cavity_volumes().size(); ++k)
      {
        if (k < access.cavity_pressures().size())
          values.push_back(access.cavity_pressures()[k]);
        values.push_back(access.cavity_volumes()[k]);
      }
    return values;
  }
} // namespace sarcomere
