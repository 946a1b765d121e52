// The Holzapfel-Ogden law (eq. 2.5) at one quadrature point: no stress in
// the reference state; the AD tangent against central differences of the
// AD stress at random deformations (near F = I and at 30 % fibre stretch)
// in a random orthonormal frame; the fibre and sheet terms switched off in
// compression; and P of the uniaxial stretch F = diag(lambda, lambda^-1/2,
// lambda^-1/2) along f0 = e1 against its closed form; the full I1 where
// J != 1.
#include <deal.II/base/numbers.h>
#include <deal.II/base/symmetric_tensor.h>

#include <sarcomere/materials/stress_response.h>
#include <sarcomere/utilities/input.h>

#include <cmath>
#include <random>
#include <tuple>

#include "tests.h"

using namespace sarcomere;

namespace
{
  // The Holzapfel-Ogden material of a scene with `settings` (entries of
  // its subsection) and the given treatment of incompressibility.
  Material
  material(const std::string &incompressibility,
           const std::string &settings = "")
  {
    ParameterHandler prm;
    Material::declare_parameters(prm);
    prm.parse_input_from_string(
      "subsection Materials\n set Passive law = Holzapfel-Ogden\n"
      " set Incompressibility = " +
      incompressibility +
      "\n set Bulk modulus = 1e5\n"
      " subsection Holzapfel-Ogden\n" +
      settings + " end\nend\n");
    Material m;
    m.parse_parameters(prm);
    return m;
  }

  // The law alone: Materials/Incompressibility = none is refused for an
  // incompressible law when a scene is read, so it is set afterwards.
  Material
  law_alone(const std::string &settings = "")
  {
    Material m          = material("penalty", settings);
    m.incompressibility = Incompressibility::none;
    return m;
  }

  std::mt19937                           rng(7);
  std::uniform_real_distribution<double> uniform(-1, 1);

  Tensor<2, 3>
  random_tensor()
  {
    Tensor<2, 3> A;
    for (unsigned int i = 0; i < 3; ++i)
      for (unsigned int j = 0; j < 3; ++j)
        A[i][j] = uniform(rng);
    return A;
  }

  // The rotation by a random angle about a random axis (Rodrigues).
  MaterialFrame
  random_frame()
  {
    Tensor<1, 3> axis({uniform(rng), uniform(rng), uniform(rng)});
    axis /= axis.norm();
    const double angle = numbers::PI * uniform(rng);
    Tensor<2, 3> K;
    K[0][1]        = -axis[2];
    K[0][2]        = axis[1];
    K[1][0]        = axis[2];
    K[1][2]        = -axis[0];
    K[2][0]        = -axis[1];
    K[2][1]        = axis[0];
    Tensor<2, 3> Q = unit_symmetric_tensor<3>();
    Q += std::sin(angle) * K + (1 - std::cos(angle)) * K * K;
    const Tensor<2, 3> Q_T = transpose(Q);
    return {Q_T[0], Q_T[1], Q_T[2]}; // the columns of Q
  }

  StressResponse
  response(const Material      &m,
           const Tensor<2, 3>  &F,
           const MaterialFrame &frame,
           const bool           tangent = true)
  {
    StressResponse r;
    passive_response(m, F, 100., frame, tangent, r);
    return r;
  }

  // max |P_ij| and max |A_iJkL|.
  double
  max_abs(const Tensor<2, 3> &P)
  {
    double value = 0;
    for (unsigned int i = 0; i < 3; ++i)
      for (unsigned int j = 0; j < 3; ++j)
        value = std::max(value, std::abs(P[i][j]));
    return value;
  }

  double
  max_abs(const Tensor<4, 3> &A)
  {
    double value = 0;
    for (unsigned int i = 0; i < 3; ++i)
      for (unsigned int j = 0; j < 3; ++j)
        value = std::max(value, max_abs(A[i][j]));
    return value;
  }

  // max |A - dP/dF| / max |A|, with central differences of step h.
  double
  tangent_error(const Material      &m,
                const Tensor<2, 3>  &F,
                const MaterialFrame &frame)
  {
    const StressResponse r     = response(m, F, frame);
    const double         h     = 1e-6;
    double               error = 0;
    for (unsigned int k = 0; k < 3; ++k)
      for (unsigned int L = 0; L < 3; ++L)
        {
          Tensor<2, 3> Fp = F, Fm = F;
          Fp[k][L] += h;
          Fm[k][L] -= h;
          const Tensor<2, 3> dP = (response(m, Fp, frame, false).P -
                                   response(m, Fm, frame, false).P) /
                                  (2 * h);
          for (unsigned int i = 0; i < 3; ++i)
            for (unsigned int J = 0; J < 3; ++J)
              error = std::max(error, std::abs(dP[i][J] - r.A[i][J][k][L]));
        }
    return error / max_abs(r.A);
  }

  double
  squared_stretch(const Tensor<2, 3> &F, const Tensor<1, 3> &direction)
  {
    const Tensor<1, 3> Fd = F * direction;
    return Fd * Fd;
  }

  // F = I + e_f f0 (x) f0 + e_t (s0 (x) s0 + n0 (x) n0) + noise.
  Tensor<2, 3>
  deformation(const MaterialFrame &frame,
              const double         fibre,
              const double         transverse,
              const double         noise)
  {
    Tensor<2, 3> F = unit_symmetric_tensor<3>();
    F += fibre * outer_product(frame.fibre, frame.fibre) +
         transverse * (outer_product(frame.sheet, frame.sheet) +
                       outer_product(frame.normal, frame.normal)) +
         noise * random_tensor();
    return F;
  }
} // namespace

int
main()
{
  LogInitializer log(2);

  // 1. The reference state is stress free, in any frame and with every
  // incompressibility treatment (the pressure of `exact` is set to 0 here).
  {
    const MaterialFrame                    frame   = random_frame();
    const Tensor<2, 3>                     I       = unit_symmetric_tensor<3>();
    const std::pair<std::string, Material> cases[] = {
      {"the law alone", law_alone()},
      {"with the penalty", material("penalty")},
      {"with the pressure", material("exact")}};
    for (const auto &[name, m] : cases)
      {
        StressResponse r;
        passive_response(m, I, 0., frame, false, r);
        deallog << "P(I) " << name << ": max |P_ij| < 1e-12 a: "
                << (max_abs(r.P) < 1e-12 * 59 ? "yes" : "NO") << std::endl;
      }
  }

  // 2. The AD tangent against central differences of the AD stress.
  for (const std::string incompressibility : {"penalty", "exact"})
    for (unsigned int sample = 0; sample < 3; ++sample)
      for (const bool stretched : {false, true})
        {
          const MaterialFrame frame = random_frame();
          const Tensor<2, 3>  F     = stretched ?
                                        deformation(frame, 0.3, -0.12, 0.03) :
                                        deformation(frame, 0., 0., 0.05);
          const double        error =
            tangent_error(material(incompressibility), F, frame);
          deallog << incompressibility << ", random frame " << sample << ", "
                  << (stretched ? "30 % fibre stretch" : "near F = I")
                  << ": |F f0| = " << std::sqrt(squared_stretch(F, frame.fibre))
                  << ", max |A - FD| / max |A| = " << error
                  << (error < 1e-6 ? "  (< 1e-6: yes)" : "  (< 1e-6: NO)")
                  << std::endl;
        }

  // 3. Tension only: in compression along f0 (s0) the stress and tangent
  // are those of the law without its fibre (sheet) term, in tension not.
  {
    const Material full       = law_alone();
    const Material no_fibre   = law_alone("  set af = 0\n"),
                   no_sheet   = law_alone("  set as = 0\n");
    const MaterialFrame frame = random_frame();
    for (const double fibre : {-0.15, 0.15})
      {
        // The sheet is shortened when the fibre is stretched, and the other
        // way round.
        const Tensor<2, 3>   F = deformation(frame, fibre, -0.5 * fibre, 0.01);
        const double         I4f = squared_stretch(F, frame.fibre);
        const double         I4s = squared_stretch(F, frame.sheet);
        const StressResponse r   = response(full, F, frame);
        for (const auto &[name, I4, m] :
             {std::tuple<std::string, double, const Material *>{"fibre",
                                                                I4f,
                                                                &no_fibre},
              {"sheet", I4s, &no_sheet}})
          {
            const StressResponse r0 = response(*m, F, frame);
            deallog << name << " " << (I4 < 1 ? "compression" : "tension")
                    << " (I4 = " << I4 << "): P and A without the " << name
                    << " term "
                    << ((r.P - r0.P).norm() == 0 && (r.A - r0.A).norm() == 0 ?
                          "the same" :
                          "differ")
                    << ", |P - P_without| / |P| = "
                    << (r.P - r0.P).norm() / r.P.norm() << std::endl;
          }
      }
  }

  // 4. Uniaxial stretch along f0 = e1 (s0 = e2, n0 = e3), J = 1:
  // C = diag(l^2, 1/l, 1/l), I1bar = l^2 + 2/l, I4f = l^2, I4s = 1/l,
  // I8fs = 0, and, from dI1bar/dF = J^-2/3 (2 F - 2/3 tr C F^-T) and
  // dI4/dF = 2 F d (x) d,
  //   P = psi1 (2 F - 2/3 I1bar F^-T) + 2 psif F e1 (x) e1
  //       + 2 psis F e2 (x) e2,
  //   psi1 = a/2 exp(b (I1bar - 3)),
  //   psii = a_i <I4i - 1> exp(b_i <I4i - 1>^2).
  {
    const double a = 59, b = 8.023, af = 18472, bf = 16.026, as = 2481,
                 bs = 11.12;
    MaterialFrame frame;
    frame.fibre[0]   = 1;
    frame.sheet[1]   = 1;
    frame.normal[2]  = 1;
    const Material m = law_alone();
    for (const double lambda : {0.9, 1.1, 1.3})
      {
        const double l_t = 1. / std::sqrt(lambda);
        Tensor<2, 3> F;
        F[0][0] = lambda;
        F[1][1] = F[2][2]          = l_t;
        const double I1_bar        = lambda * lambda + 2. / lambda;
        const double psi_1         = 0.5 * a * std::exp(b * (I1_bar - 3.));
        const double stretch       = std::max(lambda * lambda - 1., 0.);
        const double sheet_stretch = std::max(1. / lambda - 1., 0.);
        const double psi_f = af * stretch * std::exp(bf * stretch * stretch);
        const double psi_s =
          as * sheet_stretch * std::exp(bs * sheet_stretch * sheet_stretch);
        Tensor<2, 3> P;
        P[0][0] = psi_1 * (2. * lambda - 2. / 3. * I1_bar / lambda) +
                  2. * psi_f * lambda;
        P[1][1] =
          psi_1 * (2. * l_t - 2. / 3. * I1_bar / l_t) + 2. * psi_s * l_t;
        P[2][2] = psi_1 * (2. * l_t - 2. / 3. * I1_bar / l_t);

        StressResponse r;
        passive_response(m, F, 0., frame, false, r);
        const double       error = (r.P - P).norm() / P.norm();
        std::ostringstream values;
        values << std::setprecision(6) << "P11 = " << P[0][0]
               << " Pa, P22 = " << P[1][1] << " Pa, P33 = " << P[2][2] << " Pa";
        deallog << "uniaxial lambda = " << lambda << ": closed form "
                << values.str() << "; |P_AD - P| / |P| < 1e-12: "
                << (error < 1e-12 ? "yes" : "NO") << std::endl;
      }

    // A fibre stretch of 3 (bf (I4f - 1)^2 = 1026) is refused rather than
    // giving an infinite stress.
    Tensor<2, 3> F;
    F[0][0] = 3;
    F[1][1] = F[2][2] = 1. / std::sqrt(3.);
    StressResponse r;
    try
      {
        passive_response(m, F, 0., frame, true, r);
        deallog << "fibre stretch 3: no error, P11 = " << r.P[0][0]
                << std::endl;
      }
    catch (const std::exception &exc)
      {
        deallog << "fibre stretch 3: " << error_message(exc) << std::endl;
      }
  }

  // 5. I1 = full (the 2025 benchmark's form) where J != 1: with F =
  // diag(0.95, 0.97, 1.02) the fibre e1 and the sheet e2 are in compression,
  // so P = psi1 2 F, psi1 = a/2 exp(b (tr C - 3)); the isochoric form gives
  // another stress, and the AD tangent of the full form agrees with central
  // differences at random deformations.
  {
    const double  a = 59, b = 8.023;
    MaterialFrame frame;
    frame.fibre[0]  = 1;
    frame.sheet[1]  = 1;
    frame.normal[2] = 1;
    Tensor<2, 3> F;
    F[0][0]               = 0.95;
    F[1][1]               = 0.97;
    F[2][2]               = 1.02;
    const double       I1 = 0.95 * 0.95 + 0.97 * 0.97 + 1.02 * 1.02;
    const Tensor<2, 3> P  = a * std::exp(b * (I1 - 3.)) * F;
    const Material     m  = law_alone("  set I1 = full\n");
    StressResponse     full, isochoric;
    passive_response(m, F, 0., frame, false, full);
    passive_response(law_alone(), F, 0., frame, false, isochoric);
    deallog << "I1 = full, J = " << determinant(F)
            << ": |P_AD - P| / |P| < 1e-12: "
            << ((full.P - P).norm() < 1e-12 * P.norm() ? "yes" : "NO")
            << "; isochoric I1 differs by |dP| / |P| = "
            << (isochoric.P - P).norm() / P.norm() << std::endl;
    double error = 0;
    for (unsigned int sample = 0; sample < 3; ++sample)
      {
        const MaterialFrame random = random_frame();
        error                      = std::max(error,
                         tangent_error(material("penalty", "  set I1 = full\n"),
                                       deformation(random, 0.3, -0.12, 0.03),
                                       random));
      }
    deallog << "I1 = full, penalty: tangent error < 1e-6: "
            << (error < 1e-6 ? "yes" : "NO") << std::endl;
  }
}
