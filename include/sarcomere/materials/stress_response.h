// Stress and consistent tangent at one quadrature point (doc/equations.md,
// sections 1-3), from the strain energy by automatic differentiation.
#ifndef sarcomere_materials_stress_response_h
#define sarcomere_materials_stress_response_h

#include <deal.II/base/tensor.h>

#include <sarcomere/materials/material.h>

namespace sarcomere
{
  using namespace dealii;

  // Kinematics and response at a quadrature point. For the mixed
  // formulation the pressure p is an independent field and the energy is
  // Psi(F, p) = W(F) + p (J - 1): its derivatives give
  //   P = dPsi/dF,  constraint = dPsi/dp = J - 1,
  //   A = d2Psi/dF2, dP_dp = d2Psi/dFdp = J F^-T.
  // With Incompressibility = mixed penalty, Psi(F, p) = W(F) + p (J - 1)
  // - U*(p), U* the Legendre transform of U: constraint = J - J_p,
  // dconstraint_dp = -dJ_p/dp.
  struct StressResponse
  {
    Tensor<2, 3> P;              // first Piola-Kirchhoff stress
    Tensor<4, 3> A;              // dP/dF
    Tensor<2, 3> dP_dp;          // dP/dp (mixed only)
    double       constraint;     // J - 1 [- (J_p - 1)] (mixed only)
    double       dconstraint_dp; // -1/U''(J_p) (mixed penalty only)
  };

  // Passive (plus pressure) response. With `tangent` false only P and the
  // constraint are computed, with first-order AD. The energy is
  // differentiated with respect to C = F^T F (doc/performance.md), so it must
  // depend on F only through C, i.e. be objective.
  void
  passive_response(const Material      &material,
                   const Tensor<2, 3>  &F,
                   const double         pressure,
                   const MaterialFrame &frame,
                   const bool           tangent,
                   StressResponse      &response);

  // Hand-coded stress and tangent of compressible neo-Hooke (eq. 2.1),
  // kept as the reference that tests and the AD-overhead benchmark use:
  //   P = mu (F - F^-T) + lambda ln J F^-T,
  //   A_iIkK = mu d_ik d_IK + (mu - lambda ln J) F^-T_iK F^-T_kI
  //            + lambda F^-T_iI F^-T_kK.
  void
  neo_hooke_response_hand_coded(const double        mu,
                                const double        lambda,
                                const Tensor<2, 3> &F,
                                const bool          tangent,
                                StressResponse     &response);

  // Active fibre stress S_a = sigma f0 (x) f0 (eq. 3.1) added to a response:
  //   P_a = sigma (F f0) (x) f0,
  //   A_a = sigma d_ik f_J f_L + dsigma/de1D (F f0)_i f_J (F f0)_k f_L,
  // where e1D = (|F f0|^2 - 1)/2 is the fibre strain.
  void
  add_active_fibre_stress(const Tensor<2, 3> &F,
                          const Tensor<1, 3> &fibre,
                          const double        stress,
                          const double        dstress_dstrain,
                          const bool          tangent,
                          StressResponse     &response);

  // Fibre Green-Lagrange strain e1D = f0.E f0 = (|F f0|^2 - 1)/2.
  inline double
  fibre_strain(const Tensor<2, 3> &F, const Tensor<1, 3> &fibre)
  {
    const Tensor<1, 3> Ff = F * fibre;
    return 0.5 * (Ff * Ff - 1.0);
  }

  // Cauchy stress along the current fibre direction,
  // sigma_ff = (P F^T) : (f (x) f) / (J |f|^2), f = F f0.
  inline double
  fibre_cauchy_stress(const Tensor<2, 3> &F,
                      const Tensor<2, 3> &P,
                      const Tensor<1, 3> &fibre)
  {
    const Tensor<1, 3> f = F * fibre;
    return (f * (P * transpose(F) * f)) / (determinant(F) * (f * f));
  }
} // namespace sarcomere

#endif
