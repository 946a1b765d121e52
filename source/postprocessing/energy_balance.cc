#include <deal.II/base/array_view.h>
#include <deal.II/base/mpi.h>
#include <deal.II/fe/fe_values.h>

#include <sarcomere/boundary_conditions/boundary_conditions.h>
#include <sarcomere/materials/stress_response.h>
#include <sarcomere/materials/viscous_stress.h>
#include <sarcomere/postprocessing/energy_balance.h>

namespace sarcomere
{
  bool
  EnergyBalance::applies_to(const Scene &scene)
  {
    return scene.coupling || scene.time_integration.dynamic() ||
           scene.materials.viscosity > 0;
  }

  EnergyBalance::EnergyBalance(const SolverAccess &access)
    : Postprocessor(access)
    , viscous(access.scene().materials.viscosity > 0)
    , dynamic(access.scene().time_integration.dynamic())
  {
    if (!access.scene().boundary_conditions.pressure_ids.empty())
      pressure = access.scene().boundary_conditions.make_pressure();
    restart();
  }

  void
  EnergyBalance::save(StateMap &state) const
  {
    state["energy balance"] = {active_work,
                               pressure_work,
                               dissipation,
                               viscous_dissipation};
  }

  void
  EnergyBalance::load(const StateMap &state)
  {
    restart(state_entry(state, "energy balance", 4));
  }

  void
  EnergyBalance::restart(const std::vector<double> &t)
  {
    AssertThrow(t.size() == 4,
                ExcMessage("--resume: damaged energy balance state."));
    active_work         = t[0];
    pressure_work       = t[1];
    dissipation         = t[2];
    viscous_dissipation = t[3];
    evaluate(false);
  }

  EnergyBalance::Sums
  EnergyBalance::evaluate(const bool accumulate) const
  {
    Sums                  sums;
    const Discretisation &d        = access.discretisation();
    const Scene          &scene    = access.scene();
    const Material       &material = scene.materials;
    const auto           &bc       = scene.boundary_conditions;
    const VectorType     &u        = access.solution();
    const VectorType     &velocity = access.velocity();
    const double          dt       = access.time() - previous_time;
    const double          rho      = material.density;

    FEValues<3>                      fe_values(*d.mapping,
                          *d.fe,
                          d.quadrature,
                          update_values | update_gradients | update_JxW_values);
    FEFaceValues<3>                  fe_face_values(*d.mapping,
                                   *d.fe,
                                   d.face_quadrature,
                                   update_values | update_gradients |
                                     update_quadrature_points |
                                     update_normal_vectors | update_JxW_values);
    const FEValuesExtractors::Vector displacement(0);
    std::vector<Tensor<2, 3>>        grad_u(d.quadrature.size()),
      grad_v(d.quadrature.size());
    std::vector<Tensor<1, 3>> v(d.quadrature.size());
    std::vector<double>       p(d.quadrature.size());
    const bool                mixed_penalty =
      material.incompressibility == Incompressibility::mixed_penalty;
    std::vector<Tensor<1, 3>> u_face(d.face_quadrature.size()),
      u_face_old(d.face_quadrature.size());
    std::vector<Tensor<2, 3>> grad_u_face(d.face_quadrature.size());

    if (!accumulate)
      {
        previous_strain.clear();
        previous_stress.clear();
        previous_green.clear();
        previous_viscous.clear();
        previous_traction.clear();
      }
    std::size_t index = 0, face_index = 0;
    double     &stored = sums.stored;
    for (const auto &cell : d.owned_cells())
      {
        fe_values.reinit(cell);
        fe_values[displacement].get_function_gradients(u, grad_u);
        if (mixed_penalty)
          fe_values[FEValuesExtractors::Scalar(3)].get_function_values(u, p);
        if (dynamic)
          fe_values[displacement].get_function_values(velocity, v);
        if (viscous)
          fe_values[displacement].get_function_gradients(velocity, grad_v);
        PointHistory *const *points = access.point_history().cell_points(cell);
        for (unsigned int q = 0; q < grad_u.size(); ++q, ++index)
          {
            const PointHistory &point = *points[q];
            const Tensor<2, 3>  F     = unit_symmetric_tensor<3>() + grad_u[q];
            const double        JxW   = fe_values.JxW(q);
            stored += material.law->energy(F, point.frame) * JxW;
            if (material.incompressibility == Incompressibility::penalty)
              stored += volumetric_penalty_energy(determinant(F),
                                                  material.bulk_modulus) *
                        JxW;
            // p (J - 1) - U*(p) = U(J_p) + p (J - J_p) (eq. 2.3b).
            if (mixed_penalty)
              {
                const double J_p =
                  penalty_volume_ratio(p[q], material.bulk_modulus);
                stored +=
                  (volumetric_penalty_energy(J_p, material.bulk_modulus) +
                   p[q] * (determinant(F) - J_p)) *
                  JxW;
              }
            const double strain = fibre_strain(F, point.frame.fibre);
            const double stress = point.active_stress;
            if (dynamic)
              sums.kinetic += 0.5 * rho * (v[q] * v[q]) * JxW;
            if (accumulate)
              {
                sums.work -= 0.5 * (stress + previous_stress[index]) *
                             (strain - previous_strain[index]) * JxW;
                previous_strain[index] = strain;
                previous_stress[index] = stress;
              }
            else
              {
                previous_strain.push_back(strain);
                previous_stress.push_back(stress);
              }
            if (!viscous)
              continue;
            // Eq. D.9: the trapezoidal rule of S_v : E'.
            const Tensor<2, 3> E =
              0.5 * (transpose(F) * F - unit_symmetric_tensor<3>());
            const Tensor<2, 3> S =
              material.viscosity * green_strain_rate(F, grad_v[q]);
            if (accumulate)
              {
                sums.viscous += 0.5 *
                                scalar_product(S + previous_viscous[index],
                                               E - previous_green[index]) *
                                JxW;
                previous_green[index]   = E;
                previous_viscous[index] = S;
              }
            else
              {
                previous_green.push_back(E);
                previous_viscous.push_back(S);
              }
          }
        if (!cell->at_boundary())
          continue;
        for (const unsigned int f : cell->face_indices())
          {
            if (!cell->face(f)->at_boundary())
              continue;
            const auto id = cell->face(f)->boundary_id();
            if (bc.pressure_ids.count(id) != 0)
              {
                // -int p dV of the prescribed follower pressure: the
                // trapezoidal rule of the traction p cof(F) N on the wall's
                // displacement increment.
                fe_face_values.reinit(cell, f);
                fe_face_values[displacement].get_function_values(u, u_face);
                fe_face_values[displacement].get_function_gradients(
                  u, grad_u_face);
                if (accumulate)
                  fe_face_values[displacement].get_function_values(
                    previous_solution, u_face_old);
                for (unsigned int q = 0; q < u_face.size(); ++q, ++face_index)
                  {
                    const Tensor<2, 3> F =
                      unit_symmetric_tensor<3>() + grad_u_face[q];
                    const Tensor<1, 3> traction =
                      follower_pressure(
                        pressure->value(fe_face_values.quadrature_point(q),
                                        access.time()),
                        F,
                        fe_face_values.normal_vector(q),
                        false)
                        .traction;
                    if (accumulate)
                      {
                        sums.pressure +=
                          0.5 * (traction + previous_traction[face_index]) *
                          (u_face[q] - u_face_old[q]) * fe_face_values.JxW(q);
                        previous_traction[face_index] = traction;
                      }
                    else
                      previous_traction.push_back(traction);
                  }
              }
            const bool normal = bc.robin_normal_ids.count(id) != 0;
            if (!normal && bc.robin_ids.count(id) == 0)
              continue;
            const double k =
              normal ? bc.robin_normal_stiffness : bc.robin_stiffness;
            const double c =
              normal ? bc.robin_normal_damping : bc.robin_damping;
            fe_face_values.reinit(cell, f);
            fe_face_values[displacement].get_function_values(u, u_face);
            if (accumulate && dt > 0)
              fe_face_values[displacement].get_function_values(
                previous_solution, u_face_old);
            for (unsigned int q = 0; q < u_face.size(); ++q)
              {
                const Tensor<1, 3> &N    = fe_face_values.normal_vector(q);
                const double        JxW  = fe_face_values.JxW(q);
                const auto          part = [&](const Tensor<1, 3> &v) {
                  return normal ? (v * N) * (v * N) : v * v;
                };
                stored += 0.5 * k * part(u_face[q]) * JxW;
                if (accumulate && dt > 0)
                  sums.dissipated +=
                    c * part(u_face[q] - u_face_old[q]) / dt * JxW;
              }
          }
      }
    if (previous_solution.size() != u.size())
      previous_solution.reinit(u);
    previous_solution  = u;
    previous_time      = access.time();
    previous_pressures = access.cavity_pressures();
    previous_volumes   = access.cavity_volumes();
    return sums;
  }

  std::vector<double>
  EnergyBalance::values() const
  {
    const std::vector<double> p0 = previous_pressures, V0 = previous_volumes;
    const bool                step   = access.time() > previous_time;
    const MPI_Comm            comm   = access.discretisation().mpi_communicator;
    const Sums                local  = evaluate(step);
    const std::vector<double> values = {local.stored,
                                        local.kinetic,
                                        local.work,
                                        local.dissipated,
                                        local.viscous,
                                        local.pressure};
    std::vector<double>       sums(values.size());
    Utilities::MPI::sum(make_array_view(values), comm, make_array_view(sums));
    if (step)
      {
        active_work += sums[2];
        dissipation += sums[3];
        viscous_dissipation += sums[4];
        pressure_work += sums[5];
        const auto &p = access.cavity_pressures();
        const auto &V = access.cavity_volumes();
        for (unsigned int k = 0; k < p.size(); ++k)
          pressure_work -= 0.5 * (p0[k] + p[k]) * (V[k] - V0[k]);
      }
    std::vector<double> result = {active_work,
                                  pressure_work,
                                  dissipation,
                                  sums[0]};
    if (viscous)
      result.push_back(viscous_dissipation);
    if (dynamic)
      result.push_back(sums[1]);
    return result;
  }
} // namespace sarcomere
