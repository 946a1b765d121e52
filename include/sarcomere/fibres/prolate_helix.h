// The fibre rule of the 2025 cardiac elastodynamics benchmark (Arostica et
// al. 2025, CMAME 435:117485) on a ventricle with its long axis along x:
// prolate coordinates (u, v) of nested ellipsoids whose radii follow the
// transmural coordinate d, and a helix angle linear in d
// (doc/geometry.md, section 8).
#ifndef sarcomere_fibres_prolate_helix_h
#define sarcomere_fibres_prolate_helix_h

#include <deal.II/base/point.h>
#include <deal.II/base/tensor.h>

namespace sarcomere
{
  using namespace dealii;

  struct ProlateHelix
  {
    // Radii of the endocardium (d = 0) and the epicardium (d = 1); r_s(d)
    // and r_l(d) are linear in between [length unit].
    double endo_short = 25;
    double endo_long  = 90;
    double epi_short  = 35;
    double epi_long   = 97;
    // alpha(d) = helix_endo + (helix_epi - helix_endo) d [degrees].
    double helix_endo = -60;
    double helix_epi  = 60;

    // The rule's unit vectors: the fibre f0, the sheet s0 = f0 x n0 and the
    // sheet normal n0 = e_u x e_v (transmural, outward).
    struct Frame
    {
      Tensor<1, 3> fibre;
      Tensor<1, 3> sheet;
      Tensor<1, 3> sheet_normal;
    };

    // The frame at x with transmural coordinate d (P1 to P4 of
    // doc/geometry.md): u = atan2(sqrt(y^2 + z^2) / r_s, x / r_l),
    // v = pi - atan2(z, -y) (v = 0 where u < 1e-7, and on the x axis),
    // e_u, e_v the normalised derivatives of X(u, v) = (r_l cos u,
    // r_s sin u cos v, r_s sin u sin v), f0 = sin(alpha) e_u + cos(alpha)
    // e_v. Finite and unit everywhere (e_v is taken as the direction
    // (0, -sin v, cos v), also where sin u = 0).
    Frame
    frame(const Point<3> &x, const double d) const;
  };
} // namespace sarcomere

#endif
