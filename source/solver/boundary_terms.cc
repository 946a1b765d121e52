#include <sarcomere/cavities/cavity.h>
#include <sarcomere/solver/boundary_terms.h>
#include <sarcomere/solver/discretisation.h>
#include <sarcomere/utilities/space_time_function.h>

namespace sarcomere
{
  namespace
  {
    // The follower pressure p(x, t) of Boundary conditions/Pressure
    // (eq. 4.1):  R_i += int p cof(F) N . N_i dA.
    class FollowerPressure : public BoundaryTerm
    {
    public:
      FollowerPressure(const BoundaryConditionParameters &bc)
        : ids(bc.pressure_ids)
        , pressure(bc.make_pressure())
      {}

      bool
      acts_on(const types::boundary_id id) const override
      {
        return ids.count(id) != 0;
      }

      void
      add(const FaceData &face, CellTerms &cell) const override
      {
        const auto &fe        = face.fe_face_values;
        const auto &component = face.component;
        for (unsigned int q = 0; q < fe.n_quadrature_points; ++q)
          {
            const Tensor<2, 3> F = unit_symmetric_tensor<3>() + face.grad_u[q];
            const FollowerPressureResponse load =
              follower_pressure(pressure->value(fe.quadrature_point(q),
                                                face.step.t_new),
                                F,
                                fe.normal_vector(q),
                                face.tangent);
            const double JxW = fe.JxW(q);
            // N_i vanishes on the face unless i has support on it.
            for (const unsigned int i : face.face_dofs)
              {
                const unsigned int c_i = component[i];
                const double       N_i = fe.shape_value(i, q) * JxW;
                cell.residual(i) += load.traction[c_i] * N_i;
                if (face.tangent)
                  for (const unsigned int j : face.dofs)
                    cell.matrix(i, j) += (load.dtraction_dF[c_i][component[j]] *
                                          fe.shape_grad(j, q)) *
                                         N_i;
              }
          }
      }

    private:
      const std::set<types::boundary_id>       ids;
      const std::unique_ptr<SpaceTimeFunction> pressure;
    };

    // A spring-dashpot support (eq. 4.4) with the velocity v of the time
    // scheme (v = (u - u_n)/dt when quasi-static, eq. D.3 or D.5 when
    // dynamic): the traction per reference area is
    //   t = -(k u.N + c v.N) N  (normal only)  or  t = -(k u + c v),
    // so R_i += int (k u + c v)[.N N] . N_i dA, linear in u.
    class SpringDashpot : public BoundaryTerm
    {
    public:
      SpringDashpot(const std::set<types::boundary_id> &ids,
                    const double                        stiffness,
                    const double                        damping,
                    const bool                          normal_only)
        : ids(ids)
        , stiffness(stiffness)
        , damping(damping)
        , normal_only(normal_only)
      {}

      bool
      acts_on(const types::boundary_id id) const override
      {
        return ids.count(id) != 0;
      }

      void
      add(const FaceData &face, CellTerms &cell) const override
      {
        const auto  &fe        = face.fe_face_values;
        const auto  &component = face.component;
        const double viscous   = damping * face.dv_du;
        for (unsigned int q = 0; q < fe.n_quadrature_points; ++q)
          {
            const Tensor<1, 3> &N = fe.normal_vector(q);
            Tensor<1, 3>        t = stiffness * face.u[q];
            if (damping != 0)
              t += damping * face.v[q];
            if (normal_only)
              t = (t * N) * N;
            const double JxW = fe.JxW(q);
            // N_i vanishes on the face unless i has support on it.
            for (const unsigned int i : face.face_dofs)
              {
                const unsigned int c_i = component[i];
                const double       N_i = fe.shape_value(i, q) * JxW;
                cell.residual(i) += t[c_i] * N_i;
                if (!face.tangent)
                  continue;
                for (const unsigned int j : face.face_dofs)
                  {
                    const unsigned int c_j = component[j];
                    const double       coupling =
                      normal_only ? N[c_i] * N[c_j] : (c_i == c_j ? 1. : 0.);
                    cell.matrix(i, j) += (stiffness + viscous) * coupling *
                                         fe.shape_value(j, q) * N_i;
                  }
              }
          }
      }

    private:
      const std::set<types::boundary_id> ids;
      const double                       stiffness, damping;
      const bool                         normal_only;
    };

    // The pressure p_k of cavity k as the Lagrange multiplier of its volume
    // (eqs. 4.5-4.7): the energy -p_k (V_k(u) - V_target) gives
    //   R_i += -p_k dV_k/du_i,  dR_i/dp_k = -dV_k/du_i,
    //   dR_i/du_j += -p_k d2V_k/du_i du_j.
    // On a closed surface -dV/du is the follower pressure load; here it also
    // carries the pressure on the closing plane to the base ring, which
    // keeps the pressure's work equal to -p dV (the energy balance).
    class CavityPressure : public BoundaryTerm
    {
    public:
      CavityPressure(const Cavity              &cavity,
                     const unsigned int         index,
                     const std::vector<double> &pressures)
        : cavity(cavity)
        , index(index)
        , pressures(pressures)
      {}

      bool
      acts_on(const types::boundary_id id) const override
      {
        return cavity.boundary_ids.count(id) != 0;
      }

      void
      add(const FaceData &face, CellTerms &cell) const override
      {
        const double    p        = pressures[index];
        Vector<double> &gradient = cell.cavity_gradients[index];
        if (gradient.size() != cell.residual.size())
          gradient.reinit(cell.residual.size());
        Vector<double> face_gradient(cell.residual.size());
        cell.cavity_volumes[index] +=
          add_cavity_face(face.fe_face_values,
                          face.u,
                          face.grad_u,
                          face.component,
                          face.dofs,
                          cavity.base_point,
                          &face_gradient,
                          face.tangent ? &cell.matrix : nullptr,
                          -p);
        for (unsigned int i = 0; i < face_gradient.size(); ++i)
          {
            cell.residual(i) -= p * face_gradient(i);
            gradient(i) += face_gradient(i);
          }
      }

    private:
      const Cavity               cavity;
      const unsigned int         index;
      const std::vector<double> &pressures;
    };
  } // namespace

  std::vector<std::unique_ptr<BoundaryTerm>>
  make_boundary_terms(const Scene               &scene,
                      const std::vector<double> &cavity_pressures)
  {
    std::vector<std::unique_ptr<BoundaryTerm>> terms;
    const auto                                &bc = scene.boundary_conditions;
    if (!bc.pressure_ids.empty())
      terms.push_back(std::make_unique<FollowerPressure>(bc));
    if (scene.coupling)
      for (unsigned int k = 0; k < scene.cavities.size(); ++k)
        terms.push_back(std::make_unique<CavityPressure>(scene.cavities[k],
                                                         k,
                                                         cavity_pressures));
    if (!bc.robin_normal_ids.empty())
      terms.push_back(std::make_unique<SpringDashpot>(bc.robin_normal_ids,
                                                      bc.robin_normal_stiffness,
                                                      bc.robin_normal_damping,
                                                      true));
    if (!bc.robin_ids.empty())
      terms.push_back(std::make_unique<SpringDashpot>(
        bc.robin_ids, bc.robin_stiffness, bc.robin_damping, false));
    return terms;
  }
} // namespace sarcomere
