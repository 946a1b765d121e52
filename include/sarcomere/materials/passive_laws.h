// Passive strain energies of the myocardium (doc/equations.md, section 2).
//
// Each law is written once, as a function of the deformation gradient F that
// depends on F only through C = F^T F (objectivity, which the AD kernel uses),
// templated on the number type, so that the same code yields the energy in
// double precision and, with Sacado numbers, its exact first and second
// derivatives (the first Piola-Kirchhoff stress and the material tangent).
#ifndef sarcomere_materials_passive_laws_h
#define sarcomere_materials_passive_laws_h

#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/tensor.h>

#include <cmath>
#include <string>

namespace sarcomere
{
  using namespace dealii;

  enum class PassiveLaw
  {
    neo_hooke,
    guccione
  };

  // How the constraint J = 1 of the nearly incompressible tissue is treated.
  enum class Incompressibility
  {
    none,    // compressible law, the volumetric part is the law's own
    penalty, // U(J) = kappa/4 (J^2 - 1 - 2 ln J)
    exact    // Lagrange multiplier p: Psi + p (J - 1), mixed u-p elements
  };

  struct MaterialParameters
  {
    PassiveLaw        law;
    Incompressibility incompressibility;
    bool              hand_coded_tangent;

    double shear_modulus;   // mu of neo-Hooke
    double lame_lambda;     // lambda of neo-Hooke
    double bulk_modulus;    // kappa of the penalty
    double guccione_C;      // C of Guccione
    double guccione_bf;     // b_f
    double guccione_bt;     // b_t
    double guccione_bfs;    // b_fs

    static void
    declare_parameters(ParameterHandler &prm);
    void
    parse_parameters(ParameterHandler &prm);
  };

  // Compressible neo-Hooke (eq. 2.1):
  //   W = mu/2 (tr C - 3 - 2 ln J) + lambda/2 (ln J)^2.
  template <typename Number>
  Number
  neo_hooke_energy(const Tensor<2, 3, Number> &F,
                   const double                mu,
                   const double                lambda)
  {
    const Number J     = determinant(F);
    const Number log_J = std::log(J);
    return 0.5 * mu * (scalar_product(F, F) - 3.0 - 2.0 * log_J) +
           0.5 * lambda * log_J * log_J;
  }

  // Transversely isotropic Guccione law (eq. 2.2): W = C/2 (e^Q - 1) with
  //   Q = bf E_ff^2 + bt (E_ss^2 + E_nn^2 + 2 E_sn^2) + bfs (2 E_fs^2 + 2 E_fn^2),
  // of the isochoric strain E = (J^-2/3 C - I)/2: the same as the full strain
  // where J = 1, but it keeps the discrete volume change (J = 1 holds only
  // weakly with Taylor-Hood elements, approximately with a penalty) out of
  // the exponential. With the full strain, Newton's method stalls on Land
  // Problem 2 at a third of the load.
  // Q is invariant under rotations of (s, n) about f, so it is written with
  // the invariants E_ff = f.E f, |E f|^2 and tr(E^2); no sheet direction is
  // needed:
  //   2 E_fs^2 + 2 E_fn^2          = 2 (|E f|^2 - E_ff^2),
  //   E_ss^2 + E_nn^2 + 2 E_sn^2   = tr(E^2) - 2 |E f|^2 + E_ff^2.
  template <typename Number>
  Number
  guccione_energy(const Tensor<2, 3, Number> &F,
                  const Tensor<1, 3>         &fibre,
                  const double                C,
                  const double                bf,
                  const double                bt,
                  const double                bfs)
  {
    const Number         half_J_m23 = 0.5 * std::pow(determinant(F), -2.0 / 3.0);
    Tensor<2, 3, Number> E          = transpose(F) * F;
    E *= half_J_m23;
    for (unsigned int d = 0; d < 3; ++d)
      E[d][d] -= 0.5;
    const Tensor<1, 3, Number> Ef     = E * fibre;
    const Number               E_ff   = Ef * fibre;
    const Number               Ef_sqr = Ef * Ef;
    const Number               E_sqr  = scalar_product(E, E);
    const Number Q = bf * E_ff * E_ff + bt * (E_sqr - 2.0 * Ef_sqr + E_ff * E_ff) +
                     2.0 * bfs * (Ef_sqr - E_ff * E_ff);
    return 0.5 * C * (std::exp(Q) - 1.0);
  }

  // Volumetric penalty (eq. 2.3): U(J) = kappa/4 (J^2 - 1 - 2 ln J), which
  // is convex and grows without bound as J -> 0.
  template <typename Number>
  Number
  volumetric_penalty_energy(const Number &J, const double kappa)
  {
    return 0.25 * kappa * (J * J - 1.0 - 2.0 * std::log(J));
  }

  // The isochoric-plus-volumetric strain energy of the chosen passive law,
  // without the Lagrange multiplier term.
  template <typename Number>
  Number
  passive_energy(const MaterialParameters   &parameters,
                 const Tensor<2, 3, Number> &F,
                 const Tensor<1, 3>         &fibre)
  {
    Number W = (parameters.law == PassiveLaw::neo_hooke) ?
                 neo_hooke_energy(F,
                                  parameters.shear_modulus,
                                  parameters.lame_lambda) :
                 guccione_energy(F,
                                 fibre,
                                 parameters.guccione_C,
                                 parameters.guccione_bf,
                                 parameters.guccione_bt,
                                 parameters.guccione_bfs);
    if (parameters.incompressibility == Incompressibility::penalty)
      W += volumetric_penalty_energy(Number(determinant(F)),
                                     parameters.bulk_modulus);
    return W;
  }
} // namespace sarcomere

#endif
