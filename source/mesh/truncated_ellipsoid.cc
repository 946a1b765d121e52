#include <deal.II/base/exceptions.h>

#include <deal.II/base/numbers.h>
#include <deal.II/grid/grid_generator.h>
#include <deal.II/grid/grid_tools.h>
#include <deal.II/grid/manifold.h>
#include <deal.II/grid/manifold_lib.h>
#include <deal.II/grid/tria_accessor.h>
#include <deal.II/grid/tria_iterator.h>

#include <sarcomere/mesh/truncated_ellipsoid.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <vector>

namespace sarcomere
{
  using namespace dealii;

  double
  TruncatedEllipsoid::short_radius(const double t) const
  {
    return endo_short + (epi_short - endo_short) * t;
  }

  double
  TruncatedEllipsoid::long_radius(const double t) const
  {
    return endo_long + (epi_long - endo_long) * t;
  }

  namespace
  {
    // The rims of the base in a meridian plane, (height h, radius a) on the
    // endocardium and the epicardium, and the segment between them: its
    // point at lambda is (h_0 + lambda dh, a_0 + lambda da), and
    // F(lambda, t) = a^2 / rs(t)^2 + h^2 / rl(t)^2 - 1 vanishes where it
    // meets the ellipsoid t.
    struct BaseSegment
    {
      double h0, a0, dh, da;

      explicit BaseSegment(const TruncatedEllipsoid &g)
      {
        const auto rim = [](const double h, const double rs, const double rl) {
          AssertThrow(std::abs(h) < rl,
                      ExcMessage("The base must cut the endocardium and the "
                                 "epicardium (its heights below their long "
                                 "radii)."));
          return rs * std::sqrt(1. - h * h / (rl * rl));
        };
        h0 = g.base_z;
        a0 = rim(g.base_z, g.endo_short, g.endo_long);
        dh = g.epi_base_z - g.base_z;
        da = rim(g.epi_base_z, g.epi_short, g.epi_long) - a0;
      }

      // lambda(t): the root of F(., t) in [0, 1] (exact at t = 0 and 1).
      // F is quadratic in lambda, F(0, t) <= 0 (the endocardial rim lies
      // inside the ellipsoid t), so the positive root is the one.
      double
      lambda(const TruncatedEllipsoid &g, const double t) const
      {
        if (t == 0. || t == 1.)
          return t;
        const double rs = g.short_radius(t), rl = g.long_radius(t);
        const double a    = da * da / (rs * rs) + dh * dh / (rl * rl);
        const double b    = 2. * (a0 * da / (rs * rs) + h0 * dh / (rl * rl));
        const double c    = a0 * a0 / (rs * rs) + h0 * h0 / (rl * rl) - 1.;
        const double root = std::sqrt(b * b - 4. * a * c);
        // Without cancellation: -2c / (b + root) = (root - b) / 2a.
        return b >= 0 ? -2. * c / (b + root) : (root - b) / (2. * a);
      }

      // dlambda/dt = -F_t / F_lambda at the root.
      double
      lambda_derivative(const TruncatedEllipsoid &g, const double t) const
      {
        const double l  = lambda(g, t);
        const double rs = g.short_radius(t), rl = g.long_radius(t);
        const double h = h0 + l * dh, r = a0 + l * da;
        const double F_lambda = 2. * (r * da / (rs * rs) + h * dh / (rl * rl));
        const double F_t =
          -2. * r * r * (g.epi_short - g.endo_short) / (rs * rs * rs) -
          2. * h * h * (g.epi_long - g.endo_long) / (rl * rl * rl);
        return -F_t / F_lambda;
      }
    };
  } // namespace

  double
  TruncatedEllipsoid::base_height(const double t) const
  {
    if (epi_base_z == base_z)
      return base_z;
    const BaseSegment segment(*this);
    return segment.h0 + segment.lambda(*this, t) * segment.dh;
  }

  double
  TruncatedEllipsoid::base_height_derivative(const double t) const
  {
    if (epi_base_z == base_z)
      return 0.;
    const BaseSegment segment(*this);
    return segment.lambda_derivative(*this, t) * segment.dh;
  }

  Point<3>
  TruncatedEllipsoid::to_axial(const Point<3> &x) const
  {
    return Point<3>(x[(long_axis + 1) % 3],
                    x[(long_axis + 2) % 3],
                    x[long_axis]);
  }

  Point<3>
  TruncatedEllipsoid::from_axial(const Point<3> &x) const
  {
    return Point<3>(from_axial(Tensor<1, 3>(x)));
  }

  Tensor<1, 3>
  TruncatedEllipsoid::from_axial(const Tensor<1, 3> &v) const
  {
    Tensor<1, 3> result;
    result[(long_axis + 1) % 3] = v[0];
    result[(long_axis + 2) % 3] = v[1];
    result[long_axis]           = v[2];
    return result;
  }

  double
  TruncatedEllipsoid::transmural_coordinate(const Point<3> &space_point) const
  {
    const Point<3> x    = to_axial(space_point);
    const double   rho2 = x[0] * x[0] + x[1] * x[1];
    const double   z2   = x[2] * x[2];
    const double   drs  = epi_short - endo_short;
    const double   drl  = epi_long - endo_long;
    AssertThrow(rho2 + z2 > 0,
                ExcMessage("The transmural coordinate of the origin is "
                           "undefined."));
    AssertThrow(drs >= 0 && drl >= 0 && drs + drl > 0,
                ExcMessage("The epicardium must enclose the endocardium."));

    // g(t) = rho^2 / rs(t)^2 + z^2 / rl(t)^2 - 1 is convex and decreasing on
    // t > t_min, where the radii that matter are positive, and tends to
    // +infinity at t_min: Newton's method converges monotonically from the
    // left of the root, and a step from its right lands on its left.
    double t_min = -std::numeric_limits<double>::infinity();
    if (rho2 > 0 && drs > 0)
      t_min = std::max(t_min, -endo_short / drs);
    if (z2 > 0 && drl > 0)
      t_min = std::max(t_min, -endo_long / drl);

    double t = std::max(0.5, t_min + 1.0);
    for (unsigned int iteration = 0; iteration < 200; ++iteration)
      {
        const double rs = short_radius(t), rl = long_radius(t);
        const double g = rho2 / (rs * rs) + z2 / (rl * rl) - 1.;
        const double dg =
          -2. * rho2 * drs / (rs * rs * rs) - 2. * z2 * drl / (rl * rl * rl);
        AssertThrow(dg < 0,
                    ExcMessage("No transmural coordinate for this point."));
        double t_new = t - g / dg;
        if (t_new <= t_min)
          t_new = 0.5 * (t + t_min);
        const bool converged =
          std::abs(t_new - t) <= 1e-15 * std::max(1., std::abs(t));
        t = t_new;
        if (converged || g == 0.)
          break;
      }
    return t;
  }

  Tensor<1, 3>
  TruncatedEllipsoid::transmural_direction(const Point<3> &space_point) const
  {
    // g(x, t) = (x^2 + y^2) / rs^2 + z^2 / rl^2 - 1 = 0 defines t(x), and
    // dg/dt < 0, so grad t = -grad_x g / (dg/dt) points along grad_x g.
    const Point<3>     x  = to_axial(space_point);
    const double       t  = transmural_coordinate(space_point);
    const double       rs = short_radius(t), rl = long_radius(t);
    const Tensor<1, 3> n(
      {x[0] / (rs * rs), x[1] / (rs * rs), x[2] / (rl * rl)});
    return from_axial(n / n.norm());
  }

  double
  TruncatedEllipsoid::cap_volume(const double t) const
  {
    const double rs = short_radius(t), rl = long_radius(t), h = base_height(t);
    return numbers::PI * rs * rs *
           ((h + rl) - (h * h * h + rl * rl * rl) / (3. * rl * rl));
  }

  double
  TruncatedEllipsoid::wall_volume() const
  {
    if (epi_base_z == base_z)
      return cap_volume(1.) - cap_volume(0.);
    const BaseSegment s(*this);
    const double      a1 = s.a0 + s.da;
    return cap_volume(1.) - cap_volume(0.) +
           numbers::PI * (-s.dh) * (s.a0 * s.a0 + s.a0 * a1 + a1 * a1) / 3.;
  }

  namespace
  {
    // Stereographic coordinates of the ellipsoid t, seen from its far pole
    // (0, 0, rl) and scaled so that the base circle is s = |(xi, eta)| = 1.
    // With T(t) = tan(theta_base / 2), theta = pi - u the angle from the
    // apex, cos(theta_base) = -h(t) / rl, and tau = T s = tan(theta / 2):
    //   x = 2 rs T xi / D,  y = 2 rs T eta / D,  z = rl - 2 rl / D,
    //   D = 1 + T^2 (xi^2 + eta^2),
    // i.e. x = rs sin(u) cos(v), ..., z = rl cos(u) with sin(theta) =
    // 2 tau / (1 + tau^2). The map is rational, hence smooth through the
    // apex (xi = eta = 0), and conformal for a sphere. The base rim of the
    // ellipsoid t, at height h(t), is s = 1: cos(theta_base) = -h(t) / rl.
    // The charts work in the axial frame; push forward and pull back turn
    // it into space.
    double
    stereographic_scale(const TruncatedEllipsoid &geometry, const double t)
    {
      const double c = geometry.base_height(t) / geometry.long_radius(t);
      AssertThrow(std::abs(c) < 1,
                  ExcMessage("The base must cut every ellipsoid of the "
                             "wall."));
      return std::sqrt((1. + c) / (1. - c));
    }

    Point<3>
    stereographic_push_forward(const TruncatedEllipsoid &geometry,
                               const Point<3>           &chart_point)
    {
      const double xi = chart_point[0], eta = chart_point[1],
                   t  = chart_point[2];
      const double rs = geometry.short_radius(t), rl = geometry.long_radius(t);
      const double T = stereographic_scale(geometry, t);
      const double D = 1. + T * T * (xi * xi + eta * eta);
      return geometry.from_axial(Point<3>(2. * rs * T * xi / D,
                                          2. * rs * T * eta / D,
                                          rl - 2. * rl / D));
    }

    Point<3>
    stereographic_pull_back(const TruncatedEllipsoid &geometry,
                            const Point<3>           &space_point)
    {
      const Point<3> x = geometry.to_axial(space_point);
      const double   t = geometry.transmural_coordinate(space_point);
      const double rs = geometry.short_radius(t), rl = geometry.long_radius(t);
      // 1 - z / rl = 2 / D on the ellipsoid t.
      const double denominator =
        rs * stereographic_scale(geometry, t) * (1. - x[2] / rl);
      return Point<3>(x[0] / denominator, x[1] / denominator, t);
    }

    // Columns: derivatives of the push forward by xi, eta, t (in space).
    DerivativeForm<1, 3, 3>
    stereographic_gradient(const TruncatedEllipsoid &geometry,
                           const Point<3>           &chart_point)
    {
      const double xi = chart_point[0], eta = chart_point[1],
                   t  = chart_point[2];
      const double rs = geometry.short_radius(t), rl = geometry.long_radius(t);
      const double drs = geometry.epi_short - geometry.endo_short;
      const double drl = geometry.epi_long - geometry.endo_long;
      const double h   = geometry.base_height(t);
      const double c   = h / rl;
      const double dc =
        (geometry.base_height_derivative(t) * rl - h * drl) / (rl * rl);
      const double T  = stereographic_scale(geometry, t);
      const double dT = dc / (T * (1. - c) * (1. - c));
      const double A = 2. * rs * T, dA = 2. * (drs * T + rs * dT);
      const double q    = xi * xi + eta * eta;
      const double D    = 1. + T * T * q;
      const double D_xi = 2. * T * T * xi, D_eta = 2. * T * T * eta,
                   D_t = 2. * T * dT * q;

      DerivativeForm<1, 3, 3> J;
      J[0][0] = A / D - A * xi * D_xi / (D * D);
      J[0][1] = -A * xi * D_eta / (D * D);
      J[0][2] = dA * xi / D - A * xi * D_t / (D * D);
      J[1][0] = -A * eta * D_xi / (D * D);
      J[1][1] = A / D - A * eta * D_eta / (D * D);
      J[1][2] = dA * eta / D - A * eta * D_t / (D * D);
      J[2][0] = 2. * rl * D_xi / (D * D);
      J[2][1] = 2. * rl * D_eta / (D * D);
      J[2][2] = drl - 2. * drl / D + 2. * rl * D_t / (D * D);
      DerivativeForm<1, 3, 3> space_J;
      for (unsigned int j = 0; j < 3; ++j)
        {
          const Tensor<1, 3> column =
            geometry.from_axial(Tensor<1, 3>({J[0][j], J[1][j], J[2][j]}));
          for (unsigned int i = 0; i < 3; ++i)
            space_J[i][j] = column[i];
        }
      return space_J;
    }

    // Chart (xi, eta, t): used on the column of cells around the apex,
    // where polar angles are singular. Averages in the chart keep t, so new
    // points of the endocardium and epicardium are exact.
    class EllipsoidApexManifold : public ChartManifold<3, 3, 3>
    {
    public:
      explicit EllipsoidApexManifold(const TruncatedEllipsoid &geometry)
        : geometry(geometry)
      {}

      std::unique_ptr<Manifold<3, 3>>
      clone() const override
      {
        return std::make_unique<EllipsoidApexManifold>(geometry);
      }

      Point<3>
      pull_back(const Point<3> &space_point) const override
      {
        return stereographic_pull_back(geometry, space_point);
      }

      Point<3>
      push_forward(const Point<3> &chart_point) const override
      {
        return stereographic_push_forward(geometry, chart_point);
      }

      DerivativeForm<1, 3, 3>
      push_forward_gradient(const Point<3> &chart_point) const override
      {
        return stereographic_gradient(geometry, chart_point);
      }

    private:
      const TruncatedEllipsoid geometry;
    };

    // Chart (s, v, t) with xi = s cos v, eta = s sin v, periodic in v: used
    // on all other cells. Averages keep t (endocardium, epicardium) and s = 1
    // (the base), so new boundary points are exact.
    class EllipsoidPolarManifold : public ChartManifold<3, 3, 3>
    {
    public:
      explicit EllipsoidPolarManifold(const TruncatedEllipsoid &geometry)
        : ChartManifold<3, 3, 3>(Tensor<1, 3>({0., 2. * numbers::PI, 0.}))
        , geometry(geometry)
      {}

      std::unique_ptr<Manifold<3, 3>>
      clone() const override
      {
        return std::make_unique<EllipsoidPolarManifold>(geometry);
      }

      Point<3>
      pull_back(const Point<3> &space_point) const override
      {
        const Point<3> p = stereographic_pull_back(geometry, space_point);
        return Point<3>(std::hypot(p[0], p[1]), std::atan2(p[1], p[0]), p[2]);
      }

      Point<3>
      push_forward(const Point<3> &chart_point) const override
      {
        const double s = chart_point[0], v = chart_point[1];
        return stereographic_push_forward(
          geometry, Point<3>(s * std::cos(v), s * std::sin(v), chart_point[2]));
      }

      DerivativeForm<1, 3, 3>
      push_forward_gradient(const Point<3> &chart_point) const override
      {
        const double                  s = chart_point[0], v = chart_point[1];
        const double                  cv = std::cos(v), sv = std::sin(v);
        const DerivativeForm<1, 3, 3> G =
          stereographic_gradient(geometry,
                                 Point<3>(s * cv, s * sv, chart_point[2]));
        DerivativeForm<1, 3, 3> J;
        for (unsigned int i = 0; i < 3; ++i)
          {
            J[i][0] = cv * G[i][0] + sv * G[i][1];
            J[i][1] = s * (-sv * G[i][0] + cv * G[i][1]);
            J[i][2] = G[i][2];
          }
        return J;
      }

    private:
      const TruncatedEllipsoid geometry;
    };

    // Corner radius of the central square of the reference disk (the unit
    // circle is the base). Chosen by the ratio of the longest to the
    // shortest in-surface edge of a cell, worst over the mesh: about 2.0 with
    // 0.5, against 2.5 with 0.4 and 2.3 with 0.6, at every refinement.
    constexpr double central_square_radius = 0.5;
  } // namespace

  void
  make_truncated_ellipsoid(Triangulation<3>         &tria,
                           const TruncatedEllipsoid &geometry,
                           const unsigned int        n_transmural,
                           const unsigned int        n_refinements)
  {
    AssertThrow(n_transmural >= 1,
                ExcMessage("The wall needs at least one layer of cells."));

    // 1. The reference disk s <= 1 in (xi, eta): a central square (corners
    // at radius central_square_radius) and four blocks between it and the
    // unit circle, like GridGenerator::hyper_ball. This avoids the wedge
    // cells that polar coordinates would give at the apex. The blocks are
    // refined in polar coordinates, the square in Cartesian ones: the same
    // rules as the 3d charts below, so the 3d mesh is what refine_global()
    // of the charts would give in the surface directions.
    Triangulation<2> disk;
    {
      const double          a        = central_square_radius / std::sqrt(2.);
      const double          r        = 1. / std::sqrt(2.);
      std::vector<Point<2>> vertices = {Point<2>(-a, -a),
                                        Point<2>(a, -a),
                                        Point<2>(-a, a),
                                        Point<2>(a, a),
                                        Point<2>(-r, -r),
                                        Point<2>(r, -r),
                                        Point<2>(-r, r),
                                        Point<2>(r, r)};
      // Lexicographic vertex order, counter-clockwise cells.
      const unsigned int cell_vertices[5][4] = {
        {0, 1, 2, 3}, // central square
        {4, 5, 0, 1}, // eta < 0
        {2, 3, 6, 7}, // eta > 0
        {4, 0, 6, 2}, // xi < 0
        {1, 5, 3, 7}  // xi > 0
      };
      std::vector<CellData<2>> cells(5);
      for (unsigned int c = 0; c < 5; ++c)
        for (unsigned int v = 0; v < 4; ++v)
          cells[c].vertices[v] = cell_vertices[c][v];
      // Shared edges must have the same direction in both cells.
      GridTools::consistently_order_cells(cells);
      disk.create_triangulation(vertices, cells, SubCellData());

      for (const auto &cell : disk.active_cell_iterators())
        if (cell->center().norm() > a)
          cell->set_all_manifold_ids(0);
      // Afterwards, so that the square's edges stay straight.
      for (const auto &cell : disk.active_cell_iterators())
        if (cell->center().norm() < a)
          cell->set_all_manifold_ids(numbers::flat_manifold_id);
      disk.set_manifold(0, PolarManifold<2>());
      disk.refine_global(n_refinements);
    }
    Triangulation<2> flat_disk;
    GridGenerator::flatten_triangulation(disk, flat_disk);

    // 2. Extrude into the reference wall disk x [0, 1]; the extrusion
    // coordinate is 1 - t, which keeps the cells positively oriented (the
    // outward direction t points to -z at the apex).
    tria.clear();
    GridGenerator::extrude_triangulation(flat_disk, n_transmural + 1, 1., tria);

    // 3. Manifold ids (polar chart first, then the apex column, whose faces
    // with the polar blocks stay Cartesian) and boundary ids, both decided in
    // the reference coordinates.
    const double a = central_square_radius / std::sqrt(2.);
    for (const auto &cell : tria.active_cell_iterators())
      {
        const Point<3> c = cell->center();
        if (std::max(std::abs(c[0]), std::abs(c[1])) > a)
          cell->set_all_manifold_ids(TruncatedEllipsoid::polar_manifold_id);
      }
    for (const auto &cell : tria.active_cell_iterators())
      {
        const Point<3> c = cell->center();
        if (std::max(std::abs(c[0]), std::abs(c[1])) < a)
          cell->set_all_manifold_ids(TruncatedEllipsoid::apex_manifold_id);
      }
    for (const auto &cell : tria.active_cell_iterators())
      for (const auto &face : cell->face_iterators())
        if (face->at_boundary())
          {
            const double height = face->center()[2];
            if (std::abs(height - 1.) < 1e-12)
              face->set_boundary_id(TruncatedEllipsoid::endocardium_id);
            else if (std::abs(height) < 1e-12)
              face->set_boundary_id(TruncatedEllipsoid::epicardium_id);
            else
              face->set_boundary_id(geometry.base_id);
          }

    // 4. Map the vertices onto the ellipsoidal wall and attach the charts.
    GridTools::transform(
      [&geometry](const Point<3> &p) {
        return stereographic_push_forward(geometry,
                                          Point<3>(p[0], p[1], 1. - p[2]));
      },
      tria);
    tria.set_manifold(TruncatedEllipsoid::polar_manifold_id,
                      EllipsoidPolarManifold(geometry));
    tria.set_manifold(TruncatedEllipsoid::apex_manifold_id,
                      EllipsoidApexManifold(geometry));
  }

  Tensor<1, 3>
  helix_fibre_direction(const Point<3>           &space_point,
                        const TruncatedEllipsoid &geometry,
                        const double              alpha_endo_degrees,
                        const double              alpha_epi_degrees)
  {
    const Point<3> x  = geometry.to_axial(space_point);
    const double   t  = geometry.transmural_coordinate(space_point);
    const double   rs = geometry.short_radius(t), rl = geometry.long_radius(t);
    const double   rho = std::hypot(x[0], x[1]);

    // (u, v) on the ellipsoid t: sin(u) = rho / rs, cos(u) = z / rl.
    const double u  = std::atan2(rho / rs, x[2] / rl);
    const double cu = std::cos(u), su = std::sin(u);
    // Apex singularity: off the axis (rho > 0, however small) cos(v), sin(v)
    // come from x and y and n(dx/dv) = (-sin v, cos v, 0) is unit; on the axis
    // v = 0 is taken.
    const double cv = rho > 0 ? x[0] / rho : 1.;
    const double sv = rho > 0 ? x[1] / rho : 0.;

    // n(dx/du) = (rs cos u cos v, rs cos u sin v, -rl sin u) / |.|, whose
    // norm is >= min(rs, rl) > 0.
    Tensor<1, 3> e_u({rs * cu * cv, rs * cu * sv, -rl * su});
    e_u /= e_u.norm();
    const Tensor<1, 3> e_v({-sv, cv, 0.});

    const double alpha =
      (alpha_endo_degrees + (alpha_epi_degrees - alpha_endo_degrees) * t) *
      numbers::PI / 180.;
    Tensor<1, 3> f = std::sin(alpha) * e_u + std::cos(alpha) * e_v;
    return geometry.from_axial(f / f.norm());
  }
} // namespace sarcomere
