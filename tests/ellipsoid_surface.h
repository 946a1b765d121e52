// Shared by the ellipsoid tests: distance of a point from the exact surface
// of the Land 2015 truncated ellipsoid that carries a given boundary id.
#ifndef sarcomere_tests_ellipsoid_surface_h
#define sarcomere_tests_ellipsoid_surface_h

#include <deal.II/base/point.h>

#include <sarcomere/mesh/truncated_ellipsoid.h>

#include <cmath>

namespace
{
  const sarcomere::TruncatedEllipsoid geometry;

  // To first order in the (round-off) residual: |g| / |grad g| for the
  // ellipsoids g = 0, |z - base_z| for the base.
  double
  distance_from_surface(const dealii::Point<3>          &x,
                        const dealii::types::boundary_id id)
  {
    using sarcomere::TruncatedEllipsoid;
    if (id == geometry.base_id)
      return std::abs(x[2] - geometry.base_z);
    const double t = id == TruncatedEllipsoid::endocardium_id ? 0. : 1.;
    const double a = geometry.short_radius(t), c = geometry.long_radius(t);
    const double g =
      (x[0] * x[0] + x[1] * x[1]) / (a * a) + x[2] * x[2] / (c * c) - 1.;
    const double gx = 2. * x[0] / (a * a), gy = 2. * x[1] / (a * a),
                 gz = 2. * x[2] / (c * c);
    return std::abs(g) / std::sqrt(gx * gx + gy * gy + gz * gz);
  }
} // namespace

#endif
