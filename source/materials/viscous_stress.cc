#include <sarcomere/materials/viscous_stress.h>

namespace sarcomere
{
  Tensor<2, 3>
  green_strain_rate(const Tensor<2, 3> &F, const Tensor<2, 3> &F_dot)
  {
    const Tensor<2, 3> FtF_dot = transpose(F) * F_dot;
    return 0.5 * (FtF_dot + transpose(FtF_dot));
  }

  // Eq. D.8: with dE'_MJ/dF_kL = 1/2 (c_v d_ML F_kJ + F'_kM d_JL
  //   + d_ML F'_kJ + c_v F_kM d_JL),
  //   A_iJkL = d_ik S_LJ + eta/2 (c_v F_iL F_kJ + F_iL F'_kJ
  //            + (F F'^T + c_v F F^T)_ik d_JL).
  void
  add_viscous_stress(const Tensor<2, 3> &F,
                     const Tensor<2, 3> &F_dot,
                     const double        c_v,
                     const double        eta,
                     const bool          tangent,
                     StressResponse     &response)
  {
    const Tensor<2, 3> S = eta * green_strain_rate(F, F_dot);
    response.P += F * S;
    if (!tangent)
      return;
    const Tensor<2, 3> B = F * transpose(F_dot) + c_v * F * transpose(F);
    for (unsigned int i = 0; i < 3; ++i)
      for (unsigned int J = 0; J < 3; ++J)
        for (unsigned int k = 0; k < 3; ++k)
          for (unsigned int L = 0; L < 3; ++L)
            response.A[i][J][k][L] +=
              (i == k ? S[L][J] : 0.) +
              0.5 * eta *
                (c_v * F[i][L] * F[k][J] + F[i][L] * F_dot[k][J] +
                 (J == L ? B[i][k] : 0.));
  }
} // namespace sarcomere
