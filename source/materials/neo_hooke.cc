// Compressible neo-Hooke (eq. 2.1):
//   W = mu/2 (tr C - 3 - 2 ln J) + lambda/2 (ln J)^2,
// with its hand-coded stress and tangent as a reference for the AD kernel.
#include <sarcomere/materials/material.h>
#include <sarcomere/materials/stress_response.h>
#include <sarcomere/utilities/input.h>

namespace sarcomere
{
  namespace
  {
    class NeoHooke : public PassiveLawEnergy<NeoHooke>
    {
    public:
      static void
      declare_parameters(ParameterHandler &prm)
      {
        prm.declare_entry("Shear modulus",
                          "1",
                          Patterns::Double(0.,
                                           Patterns::Double::max_double_value),
                          "mu [stress unit of the scene, e.g. kPa].");
        prm.declare_entry("Lame lambda",
                          "10",
                          Patterns::Double(0.,
                                           Patterns::Double::max_double_value),
                          "lambda [stress unit].");
        prm.declare_entry("Tangent",
                          "automatic differentiation",
                          Patterns::Selection(
                            "automatic differentiation|hand-coded"),
                          "Stress and tangent from Sacado AD of the energy, "
                          "or from the hand-coded formulas of eq. 2.1 (a "
                          "reference; Incompressibility = none only).");
      }

      void
      parse_parameters(ParameterHandler &prm) override
      {
        mu         = prm.get_double("Shear modulus");
        lambda     = prm.get_double("Lame lambda");
        hand_coded = prm.get("Tangent") == "hand-coded";
        AssertThrow(mu > 0, ExcMessage("Shear modulus must be > 0."));
      }

      bool
      is_compressible() const override
      {
        return true;
      }

      template <typename Number>
      Number
      strain_energy(const Tensor<2, 3, Number> &F, const MaterialFrame &) const
      {
        const Number J     = determinant(F);
        const Number log_J = std::log(J);
        return 0.5 * mu * (scalar_product(F, F) - 3.0 - 2.0 * log_J) +
               0.5 * lambda * log_J * log_J;
      }

      bool
      has_closed_form() const override
      {
        return hand_coded;
      }

      void
      closed_form_response(const Tensor<2, 3> &F,
                           const bool          tangent,
                           StressResponse     &response) const override
      {
        neo_hooke_response_hand_coded(mu, lambda, F, tangent, response);
      }

    private:
      double mu         = 1;
      double lambda     = 10;
      bool   hand_coded = false;
    };
  } // namespace

  void
  neo_hooke_response_hand_coded(const double        mu,
                                const double        lambda,
                                const Tensor<2, 3> &F,
                                const bool          tangent,
                                StressResponse     &response)
  {
    const Tensor<2, 3> F_inv_T = transpose(invert(F));
    const double       log_J   = std::log(determinant(F));
    response.P                 = mu * (F - F_inv_T) + lambda * log_J * F_inv_T;
    response.constraint        = 0;
    if (!tangent)
      return;
    for (unsigned int i = 0; i < 3; ++i)
      for (unsigned int I = 0; I < 3; ++I)
        for (unsigned int k = 0; k < 3; ++k)
          for (unsigned int K = 0; K < 3; ++K)
            response.A[i][I][k][K] =
              (i == k && I == K ? mu : 0.) +
              (mu - lambda * log_J) * F_inv_T[i][K] * F_inv_T[k][I] +
              lambda * F_inv_T[i][I] * F_inv_T[k][K];
  }
} // namespace sarcomere

SARCOMERE_REGISTER_PASSIVE_LAW(sarcomere::NeoHooke,
                               "neo-Hooke",
                               "compressible W = mu/2 (tr C - 3 - 2 ln J) + "
                               "lambda/2 (ln J)^2.")
