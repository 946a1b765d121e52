#include <deal.II/base/mpi.h>
#include <deal.II/fe/fe_values.h>

#include <sarcomere/postprocessing/cavity_volume.h>

#include <algorithm>

namespace sarcomere
{
  // V = -1/3 int_Gamma (x - x0) . cof(F) N dA over the cavity surface, whose
  // outward normal N points into the cavity; the closing plane through x0
  // adds nothing since (x - x0) . n = 0 on it.
  double
  CavityVolume::volume() const
  {
    const Discretisation     &d = access.discretisation();
    FEFaceValues<3>           fe_face_values(*d.mapping,
                                   *d.fe,
                                   d.face_quadrature,
                                   update_values | update_gradients |
                                     update_normal_vectors | update_JxW_values |
                                     update_quadrature_points);
    const unsigned int        n_q = d.face_quadrature.size();
    std::vector<Tensor<2, 3>> grad_u(n_q);
    std::vector<Tensor<1, 3>> u(n_q);
    const auto               &ids    = access.scene().output.cavity_ids;
    const Point<3>           &x0     = access.scene().output.cavity_base_point;
    double                    volume = 0;
    for (const auto &cell : d.owned_cells())
      for (const unsigned int f : cell->face_indices())
        if (cell->face(f)->at_boundary() &&
            std::find(ids.begin(), ids.end(), cell->face(f)->boundary_id()) !=
              ids.end())
          {
            fe_face_values.reinit(cell, f);
            fe_face_values[FEValuesExtractors::Vector(0)]
              .get_function_gradients(access.solution(), grad_u);
            fe_face_values[FEValuesExtractors::Vector(0)].get_function_values(
              access.solution(), u);
            for (unsigned int q = 0; q < n_q; ++q)
              {
                const Tensor<2, 3> F = unit_symmetric_tensor<3>() + grad_u[q];
                const Tensor<1, 3> x =
                  fe_face_values.quadrature_point(q) + u[q] - x0;
                volume -= x *
                          (determinant(F) * transpose(invert(F)) *
                           fe_face_values.normal_vector(q)) *
                          fe_face_values.JxW(q) / 3.;
              }
          }
    return Utilities::MPI::sum(volume, d.mpi_communicator);
  }
} // namespace sarcomere
