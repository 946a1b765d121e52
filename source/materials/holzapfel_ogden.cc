// Orthotropic Holzapfel-Ogden law (eq. 2.5; Holzapfel & Ogden 2009, Phil.
// Trans. R. Soc. A 367:3445):
//   W = a/(2b) (exp(b (I1bar - 3)) - 1)   (or of the full I1 = tr C)
//     + sum_{i = f, s} a_i/(2 b_i) (exp(b_i <I4i - 1>^2) - 1)
//     + a_fs/(2 b_fs) (exp(b_fs I8fs^2) - 1),
// with I1bar = J^-2/3 tr C (isochoric, so that the reference state is stress
// free with the volumetric penalty too; `I1 = full` takes tr C, as the 2025
// elastodynamics benchmark does, whose reference state then carries the
// stress S = a I, balanced by the penalty within J - 1 = O(a / kappa)), I4f =
// f0.C f0, I4s = s0.C s0 and I8fs = f0.C s0 (full invariants), and <x> = max(x,
// 0): the fibres and sheets bear load only in tension. Their terms and first
// derivatives vanish at I4 = 1, so W is C1 there; the second derivative jumps
// by a_i.
#include <deal.II/base/exceptions.h>

#include <sarcomere/base/step_failure.h>
#include <sarcomere/materials/material.h>

#include <cmath>
#include <sstream>
#include <string>
#include <utility>

namespace sarcomere
{
  namespace
  {
    // exp(x) for an exponent of the law. Beyond x = 500 (exp = 1.4e217) the
    // stress and its derivatives would soon overflow; such a strain is far
    // outside the range of the law, and the error lets Newton's method treat
    // the iterate like one with an inverted element.
    template <typename Number>
    Number
    checked_exp(const Number &x, const char *exponent)
    {
      const double value = Sacado::ScalarValue<Number>::eval(x);
      if (!(value <= 500.))
        {
          std::ostringstream message;
          message << "Materials/Holzapfel-Ogden: the exponent " << exponent
                  << " = " << value
                  << " exceeds 500: the strain is far outside the range of "
                     "the law.";
          throw StepFailure(message.str());
        }
      return std::exp(x);
    }

    class HolzapfelOgden : public PassiveLawEnergy<HolzapfelOgden>
    {
    public:
      static void
      declare_parameters(ParameterHandler &prm)
      {
        const double max = Patterns::Double::max_double_value;
        prm.declare_entry("a",
                          "59",
                          Patterns::Double(0., max),
                          "a > 0, isotropic stiffness [stress unit]; the "
                          "default is the 0.059 kPa of Holzapfel and Ogden "
                          "2009 in Pa.");
        prm.declare_entry("b",
                          "8.023",
                          Patterns::Double(0., max),
                          "b > 0, isotropic exponent [-].");
        prm.declare_entry("af",
                          "18472",
                          Patterns::Double(0., max),
                          "a_f, fibre stiffness (0: no fibre term) [stress "
                          "unit].");
        prm.declare_entry("bf",
                          "16.026",
                          Patterns::Double(0., max),
                          "b_f > 0, fibre exponent [-].");
        prm.declare_entry("as",
                          "2481",
                          Patterns::Double(0., max),
                          "a_s, sheet stiffness (0: no sheet term) [stress "
                          "unit].");
        prm.declare_entry("bs",
                          "11.12",
                          Patterns::Double(0., max),
                          "b_s > 0, sheet exponent [-].");
        prm.declare_entry("afs",
                          "216",
                          Patterns::Double(0., max),
                          "a_fs, fibre-sheet shear stiffness (0: no coupling "
                          "term) [stress unit].");
        prm.declare_entry("bfs",
                          "11.436",
                          Patterns::Double(0., max),
                          "b_fs > 0, fibre-sheet exponent [-].");
        prm.declare_entry("I1",
                          "isochoric",
                          Patterns::Selection("isochoric|full"),
                          "The first invariant of the isotropic term: "
                          "isochoric, J^-2/3 tr C (the reference state is "
                          "stress free); full, tr C (the 2025 elastodynamics "
                          "benchmark and its reference codes; the reference "
                          "state then carries S = a I).");
      }

      void
      parse_parameters(ParameterHandler &prm) override
      {
        a         = prm.get_double("a");
        b         = prm.get_double("b");
        af        = prm.get_double("af");
        bf        = prm.get_double("bf");
        as        = prm.get_double("as");
        bs        = prm.get_double("bs");
        afs       = prm.get_double("afs");
        bfs       = prm.get_double("bfs");
        isochoric = prm.get("I1") == "isochoric";
        AssertThrow(a > 0, ExcMessage("a must be > 0."));
        for (const auto &[name, exponent] :
             {std::pair<const char *, double>{"b", b},
              {"bf", bf},
              {"bs", bs},
              {"bfs", bfs}})
          AssertThrow(exponent > 0,
                      ExcMessage(std::string(name) + " must be > 0."));
      }

      bool
      is_compressible() const override
      {
        return false;
      }

      bool
      uses_sheet() const override
      {
        return as > 0 || afs > 0;
      }

      template <typename Number>
      Number
      strain_energy(const Tensor<2, 3, Number> &F,
                    const MaterialFrame        &frame) const
      {
        const Tensor<2, 3, Number> C = transpose(F) * F;
        const Number               I1_bar =
          isochoric ? Number(std::pow(determinant(F), -2.0 / 3.0) * trace(C)) :
                                    Number(trace(C));
        const Tensor<1, 3, Number> C_fibre = C * frame.fibre;

        Number W =
          a / (2. * b) *
          (checked_exp(Number(b * (I1_bar - 3.0)), "b (I1bar - 3)") - 1.0);
        W +=
          tension_term(af, bf, Number(C_fibre * frame.fibre), "bf <I4f - 1>^2");
        if (as > 0)
          W += tension_term(as,
                            bs,
                            Number((C * frame.sheet) * frame.sheet),
                            "bs <I4s - 1>^2");
        if (afs > 0)
          {
            const Number I8 = C_fibre * frame.sheet;
            W += afs / (2. * bfs) *
                 (checked_exp(Number(bfs * I8 * I8), "bfs I8fs^2") - 1.0);
          }
        return W;
      }

    private:
      // a_i/(2 b_i) (exp(b_i <I4 - 1>^2) - 1): zero, with all derivatives,
      // when the direction is not stretched (I4 <= 1).
      template <typename Number>
      Number
      tension_term(const double  stiffness,
                   const double  exponent,
                   const Number &I4,
                   const char   *name) const
      {
        if (stiffness == 0 || !(Sacado::ScalarValue<Number>::eval(I4) > 1.))
          return Number(0.);
        const Number stretch = I4 - 1.0;
        return stiffness / (2. * exponent) *
               (checked_exp(Number(exponent * stretch * stretch), name) - 1.0);
      }

      // The fit of Holzapfel and Ogden 2009 to the shear tests of Dokos et
      // al. 2002, in Pa.
      double a = 59, b = 8.023, af = 18472, bf = 16.026, as = 2481, bs = 11.12,
             afs = 216, bfs = 11.436;
      bool isochoric = true;
    };
  } // namespace
} // namespace sarcomere

SARCOMERE_REGISTER_PASSIVE_LAW(sarcomere::HolzapfelOgden,
                               "Holzapfel-Ogden",
                               "orthotropic W of Holzapfel and Ogden 2009: "
                               "exponentials of I1 (isochoric or full, "
                               "Holzapfel-Ogden/I1), of the "
                               "fibre and sheet stretches I4f, I4s (in "
                               "tension only) and of the fibre-sheet shear "
                               "I8fs; with as or afs > 0 it needs "
                               "Fibres/Sheet source = ellipsoid transmural, "
                               "prolate helix or file.")
