// The viscous stress of the pseudo-potential W_v = eta/2 tr(E'^2)
// (doc/elastodynamics.md, eq. D.7): S_v = dW_v/dE' = eta E', with the rate
// of the Green strain E' = 1/2 (F'^T F + F^T F'), F' = Grad v.
#ifndef sarcomere_materials_viscous_stress_h
#define sarcomere_materials_viscous_stress_h

#include <deal.II/base/tensor.h>

#include <sarcomere/materials/stress_response.h>

namespace sarcomere
{
  using namespace dealii;

  // E' of F and F'.
  Tensor<2, 3>
  green_strain_rate(const Tensor<2, 3> &F, const Tensor<2, 3> &F_dot);

  // Adds P_v = F S_v to `response` and, with `tangent`, its derivative with
  // respect to F when F' = c_v F + const (the scheme's velocity is affine in
  // the displacement, c_v = dv/du), eq. D.8.
  void
  add_viscous_stress(const Tensor<2, 3> &F,
                     const Tensor<2, 3> &F_dot,
                     const double        velocity_coefficient,
                     const double        viscosity,
                     const bool          tangent,
                     StressResponse     &response);
} // namespace sarcomere

#endif
