// Transversely isotropic Guccione law (eq. 2.2): W = C/2 (e^Q - 1) with
//   Q = bf E_ff^2 + bt (E_ss^2 + E_nn^2 + 2 E_sn^2) + bfs (2 E_fs^2 + 2
//   E_fn^2),
// of the isochoric strain E = (J^-2/3 C - I)/2: the same as the full strain
// where J = 1, but it keeps the discrete volume change (J = 1 holds only
// weakly with Taylor-Hood elements, approximately with a penalty) out of
// the exponential. With the full strain, Newton's method stalls on Land
// Problem 2 at a third of the load.
// Q is invariant under rotations of (s, n) about f, so it is written with
// the invariants E_ff = f.E f, |E f|^2 and tr(E^2); the sheet is not needed:
//   2 E_fs^2 + 2 E_fn^2          = 2 (|E f|^2 - E_ff^2),
//   E_ss^2 + E_nn^2 + 2 E_sn^2   = tr(E^2) - 2 |E f|^2 + E_ff^2.
#include <sarcomere/materials/material.h>

namespace sarcomere
{
  namespace
  {
    class Guccione : public PassiveLawEnergy<Guccione>
    {
    public:
      static void
      declare_parameters(ParameterHandler &prm)
      {
        const double max = Patterns::Double::max_double_value;
        prm.declare_entry("C",
                          "2",
                          Patterns::Double(0., max),
                          "C [stress unit].");
        prm.declare_entry("bf",
                          "8",
                          Patterns::Double(0., max),
                          "Fibre exponent b_f [-].");
        prm.declare_entry("bt",
                          "2",
                          Patterns::Double(0., max),
                          "Transverse exponent b_t [-].");
        prm.declare_entry("bfs",
                          "4",
                          Patterns::Double(0., max),
                          "Fibre-shear exponent b_fs [-].");
      }

      void
      parse_parameters(ParameterHandler &prm) override
      {
        C   = prm.get_double("C");
        bf  = prm.get_double("bf");
        bt  = prm.get_double("bt");
        bfs = prm.get_double("bfs");
        AssertThrow(C > 0, ExcMessage("C must be > 0."));
      }

      bool
      is_compressible() const override
      {
        return false;
      }

      template <typename Number>
      Number
      strain_energy(const Tensor<2, 3, Number> &F,
                    const MaterialFrame        &frame) const
      {
        const Tensor<1, 3> &fibre = frame.fibre;
        const Number half_J_m23   = 0.5 * std::pow(determinant(F), -2.0 / 3.0);
        Tensor<2, 3, Number> E    = transpose(F) * F;
        E *= half_J_m23;
        for (unsigned int d = 0; d < 3; ++d)
          E[d][d] -= 0.5;
        const Tensor<1, 3, Number> Ef     = E * fibre;
        const Number               E_ff   = Ef * fibre;
        const Number               Ef_sqr = Ef * Ef;
        const Number               E_sqr  = scalar_product(E, E);
        const Number               Q      = bf * E_ff * E_ff +
                         bt * (E_sqr - 2.0 * Ef_sqr + E_ff * E_ff) +
                         2.0 * bfs * (Ef_sqr - E_ff * E_ff);
        return 0.5 * C * (std::exp(Q) - 1.0);
      }

    private:
      double C = 2, bf = 8, bt = 2, bfs = 4;
    };
  } // namespace
} // namespace sarcomere

SARCOMERE_REGISTER_PASSIVE_LAW(sarcomere::Guccione,
                               "Guccione",
                               "transversely isotropic W = C/2 (exp Q - 1) "
                               "of the isochoric Green strain in the fibre "
                               "frame.")
