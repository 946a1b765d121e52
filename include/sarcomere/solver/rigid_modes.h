// A quasi-static body must be held: with no Dirichlet condition or spring
// on a connected part of the mesh, the Jacobian is singular on that part's
// six rigid-body modes (three translations, three rotations), and Newton's
// method fails after the results folder was replaced. This check finds
// such a part before anything is written (doc/inputs.md).
#ifndef sarcomere_solver_rigid_modes_h
#define sarcomere_solver_rigid_modes_h

#include <sarcomere/solver/discretisation.h>
#include <sarcomere/solver/linear_algebra.h>

namespace sarcomere
{
  // Throws, naming the part and the entries that hold a body, if a
  // combination q of the rigid-body modes of a connected part of the mesh
  // (zero on the Dirichlet DoFs, |q| = 1) has |K q| <= 1e-8 stiffness,
  // with K the Jacobian of the reference configuration (springs and the
  // quasi-static dashpots c/dt included) and `stiffness` its largest
  // diagonal entry.
  void
  check_rigid_body_modes(const Discretisation &discretisation,
                         const MatrixType     &K,
                         const double          stiffness);
} // namespace sarcomere

#endif
