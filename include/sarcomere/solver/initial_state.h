// The state a run starts from (doc/elastodynamics.md, section 3): u and v
// of Time integration/Initial displacement and Initial velocity, and for
// the dynamic schemes the acceleration that balances the initial forces,
// M a_0 = -f_0 (eq. D.4 at t = 0).
#ifndef sarcomere_solver_initial_state_h
#define sarcomere_solver_initial_state_h

#include <sarcomere/scene.h>
#include <sarcomere/solver/assembler.h>
#include <sarcomere/solver/discretisation.h>
#include <sarcomere/solver/linear_algebra.h>

namespace sarcomere
{
  // The expressions at the support points of the displacement (owned
  // entries; the pressure block, if any, is zero). A non-finite value is an
  // error naming the entry.
  void
  initial_state(const Scene          &scene,
                const Discretisation &discretisation,
                VectorType           &u,
                VectorType           &v);

  // a_0 with M a_0 = -f (conjugate gradients on the consistent mass matrix
  // of the displacement block, Jacobi-preconditioned, to 1e-12 relative);
  // zero in the constrained rows and the pressure block.
  VectorType
  initial_acceleration(Assembler            &assembler,
                       const Discretisation &discretisation,
                       const VectorType     &f);
} // namespace sarcomere

#endif
