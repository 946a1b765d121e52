// Choice of the active fibre stress law and its parameters.
#ifndef sarcomere_active_laws_active_law_parameters_h
#define sarcomere_active_laws_active_law_parameters_h

#include <deal.II/base/parameter_handler.h>

#include <string>

namespace sarcomere
{
  using namespace dealii;

  enum class ActiveLawType
  {
    none,
    prescribed_tension // S_a = Ta(x, t) f0 (x) f0
  };

  struct ActiveLawParameters
  {
    ActiveLawType type;
    std::string   tension; // Ta(x, y, z, t)

    static void
    declare_parameters(ParameterHandler &prm);
    void
    parse_parameters(ParameterHandler &prm);
  };
} // namespace sarcomere

#endif
