// Choice of the active fibre stress law and its parameters.
#ifndef sarcomere_active_laws_active_law_parameters_h
#define sarcomere_active_laws_active_law_parameters_h

#include <deal.II/base/parameter_handler.h>

#include <sarcomere/active_laws/bcs_law.h>

#include <string>

namespace sarcomere
{
  using namespace dealii;

  enum class ActiveLawType
  {
    none,
    prescribed_tension, // sigma1D = Ta(x, t)
    bcs                 // Bestel-Clement-Sorine sarcomere law
  };

  struct ActiveLawParameters
  {
    ActiveLawType type;
    std::string   tension; // Ta(x, y, z, t)

    BCSParameters bcs;
    BCSTimeScheme scheme;
    std::string   initial_condition; // the seed's ini_cond_v: "kc; tau_c"

    static void
    declare_parameters(ParameterHandler &prm);
    void
    parse_parameters(ParameterHandler &prm);
  };
} // namespace sarcomere

#endif
