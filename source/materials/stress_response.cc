#include <deal.II/base/symmetric_tensor.h>
#include <deal.II/base/template_constraints.h>

#include <sarcomere/base/step_failure.h>
#include <sarcomere/materials/stress_response.h>

#include <type_traits>


namespace sarcomere
{
  namespace
  {
    // Derivatives of the energy with respect to the six components of the
    // symmetric right Cauchy-Green tensor C (doc/performance.md compares this
    // with the 9 or 10 variables F, p and with deal.II's AD::ScalarFunction,
    // which supports only the heap-allocated DFad numbers and is about ten
    // times slower here). Sacado's SFad numbers have a fixed number of
    // derivatives and live on the stack: no allocation, and nothing shared
    // between the WorkStream threads.
    constexpr int n_components = AD::n_variables;
    // Component a = (I, J), I <= J, in deal.II's unrolled SymmetricTensor
    // order.
    constexpr unsigned int row[n_components]    = {0, 1, 2, 0, 0, 1};
    constexpr unsigned int column[n_components] = {0, 1, 2, 1, 2, 2};

    using AD::FirstDerivatives;
    using AD::SecondDerivatives;

    double
    value(const FirstDerivatives &x)
    {
      return x.val();
    }

    double
    value(const SecondDerivatives &x)
    {
      return x.val().val();
    }

    double
    first_derivative(const FirstDerivatives &x, const unsigned int a)
    {
      return x.fastAccessDx(a);
    }

    double
    first_derivative(const SecondDerivatives &x, const unsigned int a)
    {
      return x.val().fastAccessDx(a);
    }

    void
    set_first_derivative(FirstDerivatives  &x,
                         const unsigned int a,
                         const double       derivative)
    {
      x.fastAccessDx(a) = derivative;
    }

    void
    set_first_derivative(SecondDerivatives &x,
                         const unsigned int a,
                         const double       derivative)
    {
      x.val().fastAccessDx(a) = derivative;
      x.fastAccessDx(a)       = derivative;
    }

    // The symmetric tensor 2 (d/dx_a), a = (I, J), of a function of x.
    template <typename ADNumber>
    Tensor<2, 3>
    twice_symmetric_gradient(const ADNumber &f)
    {
      Tensor<2, 3> gradient;
      for (unsigned int a = 0; a < n_components; ++a)
        gradient[row[a]][column[a]] = gradient[column[a]][row[a]] =
          2. * first_derivative(f, a);
      return gradient;
    }

    // The energy depends on F only through C (it is objective), so it is
    // differentiated along symmetric perturbations X of C. With the six AD
    // variables x_a, X = sum_a x_a sym(e_I (x) e_J), the deformation gradient
    //   F(x) = F + 1/2 F^-T X,  C(F(x)) = C + X + 1/4 X C^-1 X,
    // is linear in x, with dF_iK/dx_a = 1/4 (F^-T_iI d_JK + F^-T_iJ d_IK).
    template <typename ADNumber>
    Tensor<2, 3, ADNumber>
    perturbed_deformation_gradient(const Tensor<2, 3> &F,
                                   const Tensor<2, 3> &F_inv_T)
    {
      Tensor<2, 3, ADNumber> F_ad;
      for (unsigned int i = 0; i < 3; ++i)
        for (unsigned int K = 0; K < 3; ++K)
          {
            F_ad[i][K] = ADNumber(n_components, F[i][K]);
            for (unsigned int a = 0; a < n_components; ++a)
              {
                const unsigned int I = row[a], J = column[a];
                set_first_derivative(F_ad[i][K],
                                     a,
                                     0.25 * ((J == K ? F_inv_T[i][I] : 0.) +
                                             (I == K ? F_inv_T[i][J] : 0.)));
              }
          }
      return F_ad;
    }

    // Psi(F, p) = W(F) [+ p (J - 1)] and its derivatives at x = 0: with
    // ADNumber = FirstDerivatives the stress, with SecondDerivatives also
    // the tangent (doc/equations.md, eqs. 1.2, 2.4):
    //   S = 2 dPsi/dC = 2 dPsi/dx,  P = F S;
    //   D = 4 d2Psi/dCdC, from the Hessian H = d2Psi/dx2 less the part
    //   that comes from the quadratic term 1/4 X C^-1 X of C(F(x)):
    //     D_IJKL = 4 H_ab - 1/4 (S_IL B_JK + S_IK B_JL + S_JL B_IK
    //                             + S_JK B_IL),
    //   with B = C^-1, a = (I, J), b = (K, L), and
    //     A_iJkL = d_ik S_JL + F_iI F_kK D_IJKL.
    // Psi is linear in p, so dPsi/dp = J - 1 and d2Psi/dCdp = dJ/dC are read
    // from the AD number J: dP/dp = F (2 dJ/dC) = J F^-T.
    template <typename ADNumber>
    void
    differentiate_energy(const Material      &material,
                         const Tensor<2, 3>  &F,
                         const double         pressure,
                         const MaterialFrame &frame,
                         StressResponse      &response)
    {
      constexpr bool tangent = std::is_same_v<ADNumber, SecondDerivatives>;
      const bool     mixed   = has_pressure_field(material.incompressibility);

      const Tensor<2, 3>           F_inv_T = transpose(invert(F));
      const Tensor<2, 3, ADNumber> F_ad =
        perturbed_deformation_gradient<ADNumber>(F, F_inv_T);
      ADNumber psi = material.law->energy(F_ad, frame);
      if (material.incompressibility == Incompressibility::penalty)
        psi += volumetric_penalty_energy(ADNumber(determinant(F_ad)),
                                         material.bulk_modulus);
      response.constraint     = 0;
      response.dconstraint_dp = 0;
      if (mixed)
        {
          const ADNumber J = determinant(F_ad);
          psi += pressure * (J - 1.0);
          response.constraint = value(J) - 1.0;
          if constexpr (tangent)
            response.dP_dp = F * twice_symmetric_gradient(J);
          // The mixed penalty, Psi + p (J - 1) - U*(p): J - J_p and
          // -dJ_p/dp = -1/U''(J_p) (eq. 2.3b).
          if (material.incompressibility == Incompressibility::mixed_penalty)
            {
              const double kappa = material.bulk_modulus;
              const double J_p   = penalty_volume_ratio(pressure, kappa);
              response.constraint -= J_p - 1.0;
              response.dconstraint_dp =
                -1.0 / volumetric_penalty_stiffness(J_p, kappa);
            }
        }

      const Tensor<2, 3> S = twice_symmetric_gradient(psi);
      response.P           = F * S;
      if constexpr (tangent)
        {
          const Tensor<2, 3>    B = transpose(F_inv_T) * F_inv_T;
          SymmetricTensor<4, 3> D; // minor symmetries built in
          for (unsigned int a = 0; a < n_components; ++a)
            for (unsigned int b = a; b < n_components; ++b)
              {
                const unsigned int I = row[a], J = column[a];
                const unsigned int K = row[b], L = column[b];
                D[I][J][K][L] = D[K][L][I][J] =
                  4. * psi.fastAccessDx(a).fastAccessDx(b) -
                  0.25 * (S[I][L] * B[J][K] + S[I][K] * B[J][L] +
                          S[J][L] * B[I][K] + S[J][K] * B[I][L]);
              }
          // FD_iJKL = F_iI D_IJKL, then A_iJkL = d_ik S_JL + FD_iJKL F_kK.
          const Tensor<4, 3> D_full = D;
          Tensor<4, 3>       FD;
          for (unsigned int i = 0; i < 3; ++i)
            for (unsigned int J = 0; J < 3; ++J)
              for (unsigned int K = 0; K < 3; ++K)
                for (unsigned int L = 0; L < 3; ++L)
                  FD[i][J][K][L] = F[i][0] * D_full[0][J][K][L] +
                                   F[i][1] * D_full[1][J][K][L] +
                                   F[i][2] * D_full[2][J][K][L];
          for (unsigned int i = 0; i < 3; ++i)
            for (unsigned int J = 0; J < 3; ++J)
              for (unsigned int k = 0; k < 3; ++k)
                for (unsigned int L = 0; L < 3; ++L)
                  response.A[i][J][k][L] =
                    (i == k ? S[J][L] : 0.) + FD[i][J][0][L] * F[k][0] +
                    FD[i][J][1][L] * F[k][1] + FD[i][J][2][L] * F[k][2];
        }
    }
  } // namespace

  void
  passive_response(const Material      &material,
                   const Tensor<2, 3>  &F,
                   const double         pressure,
                   const MaterialFrame &frame,
                   const bool           tangent,
                   StressResponse      &response)
  {
    if (!(determinant(F) > 0))
      throw StepFailure("Inverted element: det F <= 0 at a quadrature point.");
    response.dconstraint_dp = 0;
    if (material.law->has_closed_form())
      material.law->closed_form_response(F, tangent, response);
    else if (tangent)
      differentiate_energy<SecondDerivatives>(
        material, F, pressure, frame, response);
    else
      differentiate_energy<FirstDerivatives>(
        material, F, pressure, frame, response);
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
