// The transmural coordinate and the Land 2015 Problem 3 helix fibre (alpha =
// 90 deg at the endocardium, -90 deg at the epicardium): t on the surfaces,
// and at sample points t, |f|, f tangent to the ellipsoid t, and the angle of
// f against the circumferential direction, including at and near the apex.
#include <deal.II/base/numbers.h>

#include <sarcomere/mesh/truncated_ellipsoid.h>

#include <cmath>
#include <sstream>
#include <string>

#include "tests.h"

using namespace sarcomere;

namespace
{
  const TruncatedEllipsoid geometry;

  Point<3>
  ellipsoid_point(const double t, const double u, const double v)
  {
    const double rs = geometry.short_radius(t), rl = geometry.long_radius(t);
    return Point<3>(rs * std::sin(u) * std::cos(v),
                    rs * std::sin(u) * std::sin(v),
                    rl * std::cos(u));
  }

  // Rounds to 1e-10 so that round-off (and -0) does not show in the output.
  double
  rounded(const double x)
  {
    return std::round(x * 1e10) / 1e10 + 0.;
  }

  std::string
  label(const std::string &name, const double value)
  {
    std::ostringstream out;
    out << name << " " << value;
    return out.str();
  }

  // Checks and prints f at x. The circumferential direction c = (-y, x, 0)
  // / rho and the meridional m = c x n (n the normal of the ellipsoid t,
  // m points to the apex like dx/du) are built here independently of the
  // library; on the axis they are undefined and f itself is printed.
  void
  check_fibre(const std::string &label, const Point<3> &x)
  {
    const Tensor<1, 3> f = helix_fibre_direction(x, geometry, 90., -90.);
    const double       t = geometry.transmural_coordinate(x);
    const bool         finite =
      std::isfinite(f[0]) && std::isfinite(f[1]) && std::isfinite(f[2]);
    const double rs = geometry.short_radius(t), rl = geometry.long_radius(t);
    Tensor<1, 3> n({x[0] / (rs * rs), x[1] / (rs * rs), x[2] / (rl * rl)});
    n /= n.norm();

    deallog << label << ": t " << rounded(t) << ", finite "
            << (finite ? "yes" : "no") << ", | |f| - 1 | < 1e-14 "
            << (std::abs(f.norm() - 1.) < 1e-14 ? "yes" : "no")
            << ", |f.n| < 1e-12 " << (std::abs(f * n) < 1e-12 ? "yes" : "no");
    const double rho = std::hypot(x[0], x[1]);
    if (rho > 0)
      {
        const Tensor<1, 3> c({-x[1] / rho, x[0] / rho, 0.});
        const Tensor<1, 3> m = cross_product_3d(c, n);
        const double angle   = std::atan2(f * m, f * c) * 180. / numbers::PI;
        deallog << ", angle to circumferential " << rounded(angle)
                << " deg (expected " << rounded(90. - 180. * t) << ")";
      }
    else
      deallog << ", f = " << rounded(f[0]) << " " << rounded(f[1]) << " "
              << rounded(f[2]);
    deallog << std::endl;
  }
} // namespace

int
main()
{
  LogInitializer log(6);

  // t on the endocardium and epicardium, over a grid of (u, v) from the apex
  // to the base.
  {
    double max_endo = 0, max_epi = 0;
    for (unsigned int i = 0; i <= 40; ++i)
      for (unsigned int j = 0; j < 16; ++j)
        {
          const double v = 2. * numbers::PI * j / 16.;
          for (const double t : {0., 1.})
            {
              const double u_base =
                std::acos(geometry.base_z / geometry.long_radius(t));
              const double u = numbers::PI - (numbers::PI - u_base) * i / 40.;
              const double error = std::abs(
                geometry.transmural_coordinate(ellipsoid_point(t, u, v)) - t);
              (t == 0. ? max_endo : max_epi) =
                std::max(t == 0. ? max_endo : max_epi, error);
            }
        }
    deallog << "endocardium: max |t - 0| < 1e-14: "
            << (max_endo < 1e-14 ? "yes" : "no") << std::endl;
    deallog << "epicardium: max |t - 1| < 1e-14: "
            << (max_epi < 1e-14 ? "yes" : "no") << std::endl;
  }

  // Through the wall at mid-ventricle (u = 2) and at the base.
  for (const double t : {0., 0.25, 0.5, 0.75, 1.})
    check_fibre(label("mid-ventricle, t =", t), ellipsoid_point(t, 2., 0.7));
  for (const double t : {0., 0.5, 1.})
    check_fibre(label("base, t =", t),
                ellipsoid_point(t,
                                std::acos(geometry.base_z /
                                          geometry.long_radius(t)),
                                -2.5));
  // Approaching the apex on the ellipsoid t = 0.25 (alpha = 45 deg), then on
  // the axis.
  for (const double distance : {1e-2, 1e-6, 1e-10, 1e-14})
    check_fibre(label("near apex, t = 0.25, pi - u =", distance),
                ellipsoid_point(0.25, numbers::PI - distance, 1.1));
  check_fibre("near apex, t = 0.25, x = (1e-200, 0, -17.75)",
              Point<3>(1e-200, 0., -17.75));
  check_fibre("endocardial apex", Point<3>(0., 0., -17.));
  check_fibre("mid-wall apex", Point<3>(0., 0., -18.5));
  check_fibre("epicardial apex", Point<3>(0., 0., -20.));
}
