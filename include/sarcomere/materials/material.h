// The passive material of a scene: the passive law (a plugin, see
// passive_law.h) and the treatment of incompressibility
// (doc/equations.md, eqs. 2.3-2.4).
#ifndef sarcomere_materials_material_h
#define sarcomere_materials_material_h

#include <deal.II/base/parameter_handler.h>

#include <sarcomere/materials/passive_law.h>

#include <cmath>
#include <memory>
#include <string>

namespace sarcomere
{
  using namespace dealii;

  // How the constraint J = 1 of the nearly incompressible tissue is treated.
  enum class Incompressibility
  {
    none,          // compressible law, the volumetric part is the law's own
    penalty,       // U(J) = kappa/4 (J^2 - 1 - 2 ln J)
    mixed_penalty, // the same U through a pressure field (eq. 2.3b)
    exact          // Lagrange multiplier p: Psi + p (J - 1), mixed u-p elements
  };

  // Whether `i` has a pressure field (mixed u-p elements): exact and the
  // mixed penalty.
  inline bool
  has_pressure_field(const Incompressibility i)
  {
    return i == Incompressibility::exact ||
           i == Incompressibility::mixed_penalty;
  }

  struct Material
  {
    std::string                 law_name;
    std::unique_ptr<PassiveLaw> law;
    Incompressibility           incompressibility;
    double                      bulk_modulus; // kappa of the penalty
    double                      density;      // rho of the inertia
    double                      viscosity;    // eta of W_v = eta/2 tr(E'^2)

    static void
    declare_parameters(ParameterHandler &prm);
    void
    parse_parameters(ParameterHandler &prm);
  };

  // Volumetric penalty (eq. 2.3): U(J) = kappa/4 (J^2 - 1 - 2 ln J), which
  // is convex and grows without bound as J -> 0.
  template <typename Number>
  Number
  volumetric_penalty_energy(const Number &J, const double kappa)
  {
    return 0.25 * kappa * (J * J - 1.0 - 2.0 * std::log(J));
  }

  // The volume ratio of the pressure p of the penalty, U'(J_p) = p with
  // U' = kappa/2 (J - 1/J): J_p = p/kappa + sqrt((p/kappa)^2 + 1)
  // (eq. 2.3b).
  inline double
  penalty_volume_ratio(const double p, const double kappa)
  {
    const double s = p / kappa;
    return s + std::sqrt(s * s + 1.0);
  }

  // U''(J) = kappa/2 (1 + 1/J^2).
  inline double
  volumetric_penalty_stiffness(const double J, const double kappa)
  {
    return 0.5 * kappa * (1.0 + 1.0 / (J * J));
  }
} // namespace sarcomere

#endif
