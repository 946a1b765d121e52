// Fibre direction f0 in the reference configuration.
#ifndef sarcomere_fibres_fibres_h
#define sarcomere_fibres_fibres_h

#include <deal.II/base/function_parser.h>
#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/point.h>
#include <deal.II/base/tensor.h>

#include <memory>
#include <string>

namespace sarcomere
{
  using namespace dealii;

  struct FibreParameters
  {
    std::string direction; // three expressions of x, y, z separated by ';'

    static void
    declare_parameters(ParameterHandler &prm);
    void
    parse_parameters(ParameterHandler &prm);
  };

  // The fibre field: evaluates the expression and normalises it; a
  // zero-length fibre is an error naming the point.
  class FibreField
  {
  public:
    explicit FibreField(const FibreParameters &parameters);

    Tensor<1, 3>
    direction(const Point<3> &x) const;

  private:
    std::unique_ptr<FunctionParser<3>> expression;
  };
} // namespace sarcomere

#endif
