#include <deal.II/base/numbers.h>

#include <sarcomere/fibres/prolate_helix.h>

#include <cmath>

namespace sarcomere
{
  ProlateHelix::Frame
  ProlateHelix::frame(const Point<3> &x, const double d) const
  {
    // (P1) the radii of the ellipsoid d.
    const double rs  = endo_short + (epi_short - endo_short) * d;
    const double rl  = endo_long + (epi_long - endo_long) * d;
    const double rho = std::hypot(x[1], x[2]);

    // (P2) u = atan2(rho / r_s, x / r_l); v = pi - atan2(z, -y), i.e.
    // cos v = y / rho, sin v = z / rho, taken from y and z (exact for any
    // rho > 0); v = 0 where u < 1e-7 and on the axis, where it is undefined.
    const double u    = std::atan2(rho / rs, x[0] / rl);
    const bool   pole = u < 1e-7 || rho == 0;
    const double cu = std::cos(u), su = std::sin(u);
    const double cv = pole ? 1. : x[1] / rho, sv = pole ? 0. : x[2] / rho;

    // (P3) e_u = dX/du / |dX/du|, |dX/du| >= min(r_s, r_l) > 0; e_v =
    // dX/dv / |dX/dv| = (0, -sin v, cos v), which stays unit where
    // dX/dv = r_s sin u (0, -sin v, cos v) vanishes. They are orthogonal.
    Tensor<1, 3> e_u({-rl * su, rs * cu * cv, rs * cu * sv});
    e_u /= e_u.norm();
    const Tensor<1, 3> e_v({0., -sv, cv});

    // (P4) the helix angle, the fibre and the sheet.
    const double alpha =
      (helix_endo + (helix_epi - helix_endo) * d) * numbers::PI / 180.;
    Frame frame;
    frame.fibre = std::sin(alpha) * e_u + std::cos(alpha) * e_v;
    frame.fibre /= frame.fibre.norm();
    frame.sheet_normal = cross_product_3d(e_u, e_v);
    frame.sheet_normal /= frame.sheet_normal.norm();
    frame.sheet = cross_product_3d(frame.fibre, frame.sheet_normal);
    frame.sheet /= frame.sheet.norm();
    return frame;
  }
} // namespace sarcomere
