// Land et al. 2015 truncated ellipsoid (Problems 2 and 3), tetrahedra.
// Wall between the endocardium (rs = 7, rl = 17) and the epicardium (rs = 10,
// rl = 20) [mm], x = (rs sin u cos v, rs sin u sin v, rl cos u), cut by the
// base plane z = 5. Built as the revolution of the meridian section about the
// long axis z (OpenCASCADE), so that mesh nodes lie on the exact surfaces.
//
// Physical groups: volume 1; surfaces 0 = base, 1 = endocardium,
// 2 = epicardium (deal.II material and boundary ids, see doc/geometry.md).
//
// Regenerate (Gmsh 4.8, MSH 2.2 ASCII, from this folder):
//   gmsh -3 -setnumber h 2.4 -format msh22 ellipsoid.geo -o ellipsoid_coarse.msh
//   gmsh -3 -setnumber h 1.2 -format msh22 ellipsoid.geo -o ellipsoid_medium.msh
//   gmsh -3 -setnumber h 0.8 -format msh22 ellipsoid.geo -o ellipsoid_fine.msh
SetFactory("OpenCASCADE");

DefineConstant[ h = {1.2, Name "Target element size [mm]"} ];

endo_short = 7;  endo_long = 17;
epi_short  = 10; epi_long  = 20;
base_z     = 5;

// Meridian section in the half plane y = 0, x >= 0.
endo_base_x = endo_short * Sqrt(1 - (base_z / endo_long)^2);
epi_base_x  = epi_short * Sqrt(1 - (base_z / epi_long)^2);

Point(1) = {0, 0, 0};                    // centre of both ellipses
Point(2) = {0, 0, -endo_long};           // endocardial apex
Point(3) = {endo_base_x, 0, base_z};     // endocardial base
Point(4) = {0, 0, -epi_long};            // epicardial apex
Point(5) = {epi_base_x, 0, base_z};      // epicardial base

// Arcs {start, centre, point on the major axis, end}.
Ellipse(1) = {2, 1, 2, 3};               // endocardium
Line(2)    = {3, 5};                     // base
Ellipse(3) = {5, 1, 4, 4};               // epicardium
Line(4)    = {4, 2};                     // wall on the long axis
Curve Loop(1) = {1, 2, 3, 4};
Plane Surface(1) = {1};

Extrude {{0, 0, 1}, {0, 0, 0}, 2 * Pi} { Surface{1}; }
// A full revolution leaves the section as a free surface inside the wall.
Delete { Surface{1}; }

eps = 1e-3;
base() = Surface In BoundingBox{-epi_short - eps, -epi_short - eps, base_z - eps,
                                 epi_short + eps, epi_short + eps, base_z + eps};
endo() = Surface In BoundingBox{-endo_short - eps, -endo_short - eps, -endo_long - eps,
                                 endo_short + eps, endo_short + eps, base_z + eps};
endo() -= base();
epi() = Surface{:};
epi() -= base();
epi() -= endo();

// The stream reader GridIn::read_msh(std::istream &) takes the tags as ids;
// the file reader read_msh(filename) (Gmsh API) ignores unnamed groups and
// parses names "BoundaryID:n" / "MaterialID:n". A named group cannot have tag
// 0 (Gmsh then picks a tag), so the base is unnamed and gets id 0 from the
// tag (stream reader) or as the default (file reader).
Physical Volume("MaterialID:1", 1) = Volume{:};
Physical Surface(0) = base();
Physical Surface("BoundaryID:1", 1) = endo();
Physical Surface("BoundaryID:2", 2) = epi();

Mesh.MeshSizeMin = h;
Mesh.MeshSizeMax = h;
Mesh.MeshSizeFromCurvature = 0;
