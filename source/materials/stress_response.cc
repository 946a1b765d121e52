#include <deal.II/differentiation/ad.h>
#include <deal.II/fe/fe_values_extractors.h>
#include <deal.II/lac/full_matrix.h>
#include <deal.II/lac/vector.h>

#include <sarcomere/materials/stress_response.h>

namespace sarcomere
{
  namespace
  {
    namespace AD = Differentiation::AD;

    // Differentiate Psi(F, p) = W(F) [+ p (J - 1)] with respect to the
    // kinematic variables (not the cell DoFs): 9 (or 10) independent
    // variables at the quadrature point.
    template <AD::NumberTypes ad_type_code>
    void
    differentiate_energy(const MaterialParameters &parameters,
                         const Tensor<2, 3>       &F,
                         const double              pressure,
                         const Tensor<1, 3>       &fibre,
                         const bool                tangent,
                         StressResponse           &response)
    {
      using ADHelper     = AD::ScalarFunction<3, ad_type_code, double>;
      using ADNumberType = typename ADHelper::ad_type;

      const bool mixed =
        parameters.incompressibility == Incompressibility::exact;
      const FEValuesExtractors::Tensor<2> F_dofs(0);
      const FEValuesExtractors::Scalar    p_dof(
        Tensor<2, 3>::n_independent_components);

      ADHelper ad_helper(Tensor<2, 3>::n_independent_components +
                         (mixed ? 1 : 0));
      ad_helper.register_independent_variable(F, F_dofs);
      if (mixed)
        ad_helper.register_independent_variable(pressure, p_dof);

      const Tensor<2, 3, ADNumberType> F_ad =
        ad_helper.get_sensitive_variables(F_dofs);
      ADNumberType psi = passive_energy(parameters, F_ad, fibre);
      if (mixed)
        {
          const ADNumberType p_ad = ad_helper.get_sensitive_variables(p_dof);
          psi += p_ad * (determinant(F_ad) - 1.0);
        }
      ad_helper.register_dependent_variable(psi);

      Vector<double> Dpsi(ad_helper.n_independent_variables());
      ad_helper.compute_gradient(Dpsi);
      response.P = ad_helper.extract_gradient_component(Dpsi, F_dofs);
      response.constraint =
        mixed ? double(ad_helper.extract_gradient_component(Dpsi, p_dof)) : 0.;

      if (tangent)
        {
          FullMatrix<double> D2psi(ad_helper.n_independent_variables(),
                                   ad_helper.n_independent_variables());
          ad_helper.compute_hessian(D2psi);
          response.A =
            ad_helper.extract_hessian_component(D2psi, F_dofs, F_dofs);
          if (mixed)
            response.dP_dp =
              ad_helper.extract_hessian_component(D2psi, F_dofs, p_dof);
        }
    }
  } // namespace

  void
  passive_response(const MaterialParameters &parameters,
                   const Tensor<2, 3>       &F,
                   const double              pressure,
                   const Tensor<1, 3>       &fibre,
                   const bool                tangent,
                   StressResponse           &response)
  {
    AssertThrow(determinant(F) > 0,
                ExcMessage("Inverted element: det F <= 0 at a quadrature "
                           "point."));
    if (parameters.hand_coded_tangent)
      neo_hooke_response_hand_coded(parameters.shear_modulus,
                                    parameters.lame_lambda,
                                    F,
                                    tangent,
                                    response);
    else if (tangent)
      differentiate_energy<AD::NumberTypes::sacado_dfad_dfad>(
        parameters, F, pressure, fibre, true, response);
    else
      differentiate_energy<AD::NumberTypes::sacado_dfad>(
        parameters, F, pressure, fibre, false, response);
  }

  void
  neo_hooke_response_hand_coded(const double        mu,
                                const double        lambda,
                                const Tensor<2, 3> &F,
                                const bool          tangent,
                                StressResponse     &response)
  {
    const Tensor<2, 3> F_inv_T = transpose(invert(F));
    const double       log_J   = std::log(determinant(F));
    response.P          = mu * (F - F_inv_T) + lambda * log_J * F_inv_T;
    response.constraint = 0;
    if (!tangent)
      return;
    for (unsigned int i = 0; i < 3; ++i)
      for (unsigned int I = 0; I < 3; ++I)
        for (unsigned int k = 0; k < 3; ++k)
          for (unsigned int K = 0; K < 3; ++K)
            response.A[i][I][k][K] =
              (i == k && I == K ? mu : 0.) +
              (mu - lambda * log_J) * F_inv_T[i][K] * F_inv_T[k][I] +
              lambda * F_inv_T[i][I] * F_inv_T[k][K];
  }

  void
  add_active_fibre_stress(const Tensor<2, 3> &F,
                          const Tensor<1, 3> &fibre,
                          const double        stress,
                          const double        dstress_dstrain,
                          const bool          tangent,
                          StressResponse     &response)
  {
    const Tensor<1, 3> Ff = F * fibre;
    response.P += stress * outer_product(Ff, fibre);
    if (!tangent)
      return;
    for (unsigned int i = 0; i < 3; ++i)
      for (unsigned int J = 0; J < 3; ++J)
        for (unsigned int k = 0; k < 3; ++k)
          for (unsigned int L = 0; L < 3; ++L)
            response.A[i][J][k][L] +=
              (i == k ? stress * fibre[J] * fibre[L] : 0.) +
              dstress_dstrain * Ff[i] * fibre[J] * Ff[k] * fibre[L];
  }
} // namespace sarcomere
