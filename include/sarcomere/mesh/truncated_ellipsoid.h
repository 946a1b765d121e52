// Left-ventricle geometry of Land et al. 2015 (Problems 2 and 3) and of the
// 2025 cardiac elastodynamics benchmark: the wall between two nested
// ellipsoids cut by the base (a plane, or a cone between the rims), its
// hexahedral mesh with exact curved boundaries, the helix fibre rule and
// the transmural sheet direction. See doc/geometry.md.
#ifndef sarcomere_mesh_truncated_ellipsoid_h
#define sarcomere_mesh_truncated_ellipsoid_h

#include <deal.II/base/point.h>
#include <deal.II/base/tensor.h>
#include <deal.II/base/types.h>
#include <deal.II/grid/tria.h>

namespace sarcomere
{
  // The family of ellipsoids x = (rs sin u cos v, rs sin u sin v, rl cos u)
  // with rs(t) = endo_short + (epi_short - endo_short) t and rl(t) likewise,
  // t in [0, 1] the transmural coordinate (0 endocardium, 1 epicardium), in
  // the axial frame, whose third axis is the long axis. The wall is cut by
  // the base: the plane z = base_z if epi_base_z = base_z, else the cone
  // between the endocardial rim at z = base_z and the epicardial rim at
  // z = epi_base_z. The long axis is the coordinate `long_axis` of space: 2
  // (z, the axial frame itself) or 0 (x: (x, y, z) = (z', x', y') of the
  // axial (x', y', z')), or 1. Lengths in mm (Land 2015 defaults).
  struct TruncatedEllipsoid
  {
    double       endo_short = 7;
    double       endo_long  = 17;
    double       epi_short  = 10;
    double       epi_long   = 20;
    double       base_z     = 5;
    double       epi_base_z = 5;
    unsigned int long_axis  = 2;

    // Boundary ids set by make_truncated_ellipsoid() (and by the physical
    // surface tags of meshes/ellipsoid_*.msh, whose base is 0).
    dealii::types::boundary_id                  base_id        = 0;
    static constexpr dealii::types::boundary_id endocardium_id = 1;
    static constexpr dealii::types::boundary_id epicardium_id  = 2;

    // Manifold ids set by make_truncated_ellipsoid(): the polar chart (t, s,
    // v) on all cells away from the long axis, and the stereographic chart
    // (xi, eta, t) on the column of cells around the apex.
    static constexpr dealii::types::manifold_id polar_manifold_id = 0;
    static constexpr dealii::types::manifold_id apex_manifold_id  = 1;

    // rs(t), rl(t): linear in t.
    double
    short_radius(const double t) const;
    double
    long_radius(const double t) const;

    // The height h(t) along the long axis of the base rim of the ellipsoid
    // t, and dh/dt: base_z for a plane; else where the straight segment
    // between the rims (in a meridian plane) meets the ellipsoid t.
    double
    base_height(const double t) const;
    double
    base_height_derivative(const double t) const;

    // A point or a vector of space in the axial frame, and back.
    dealii::Point<3>
    to_axial(const dealii::Point<3> &x) const;
    dealii::Point<3>
    from_axial(const dealii::Point<3> &x) const;
    dealii::Tensor<1, 3>
    from_axial(const dealii::Tensor<1, 3> &v) const;

    // The t whose ellipsoid passes through x: the root of
    // (x^2 + y^2) / rs(t)^2 + z^2 / rl(t)^2 = 1, which is unique because the
    // left side decreases monotonically in t (nested ellipsoids). Newton's
    // method from the convex side, to ~1e-14. Any x but the origin.
    double
    transmural_coordinate(const dealii::Point<3> &x) const;

    // The transmural direction at x: the outward unit normal of the
    // ellipsoid t = transmural_coordinate(x) through x, grad t / |grad t| =
    // n((x / rs^2, y / rs^2, z / rl^2)) at that t (doc/geometry.md, G6).
    // Any x but the origin.
    dealii::Tensor<1, 3>
    transmural_direction(const dealii::Point<3> &x) const;

    // Volume enclosed by the ellipsoid t below the plane of its base rim,
    // pi rs^2 [(h + rl) - (h^3 + rl^3) / (3 rl^2)] with h = base_height(t);
    // cap_volume(0) is the cavity closed by the plane of the endocardial rim.
    double
    cap_volume(const double t) const;

    // Exact volume of the wall: cap_volume(1) - cap_volume(0), plus the
    // frustum of the cone between the planes of the two rims (signed: h_0 -
    // h_1 > 0 adds it), pi (h_0 - h_1) (a_0^2 + a_0 a_1 + a_1^2) / 3 with a_t
    // the radius of the rim of the ellipsoid t.
    double
    wall_volume() const;
  };

  // Hexahedral mesh of the wall, generated in code (doc/geometry.md, "Hex
  // mesh"). The in-surface layout is a disk (a central square plus four
  // curved blocks) in stereographic coordinates (xi, eta) of the ellipsoids,
  // refined `n_refinements` times in the surface only (4 * 2^n_refinements
  // cells around the circumference, 5 * 4^n_refinements cells per layer)
  // and extruded into `n_transmural` layers of equal thickness in t: the mesh
  // has 5 * 4^n_refinements * n_transmural cells. Every boundary vertex lies
  // on its exact surface (boundary ids: TruncatedEllipsoid::base_id,
  // endocardium_id, epicardium_id), and charts of the exact geometry are
  // attached (TruncatedEllipsoid::polar_manifold_id, apex_manifold_id), so
  // that refine_global() and MappingQ(2) follow the exact surfaces. `tria`
  // is cleared first.
  void
  make_truncated_ellipsoid(dealii::Triangulation<3> &tria,
                           const TruncatedEllipsoid &geometry,
                           const unsigned int        n_transmural,
                           const unsigned int        n_refinements);

  // The Problem 3 fibre (Land 2015): alpha = alpha_endo + (alpha_epi -
  // alpha_endo) t, f = sin(alpha) n(dx/du) + cos(alpha) n(dx/dv), n(.) the
  // normalisation, with (u, v) the ellipsoidal angles of x on its own
  // ellipsoid t = transmural_coordinate(x). Unit length. The rule is singular
  // on the long axis (dx/dv = 0 at u = pi): off the axis, n(dx/dv) =
  // (-y, x, 0) / sqrt(x^2 + y^2) is used, which is unit for any distance from
  // the axis; on the axis itself v is undefined and v = 0 is used (the limit
  // along the meridian y = 0, x > 0), so f is unit and finite everywhere but
  // jumps at the apex.
  dealii::Tensor<1, 3>
  helix_fibre_direction(const dealii::Point<3>   &x,
                        const TruncatedEllipsoid &geometry,
                        const double              alpha_endo_degrees,
                        const double              alpha_epi_degrees);
} // namespace sarcomere

#endif
