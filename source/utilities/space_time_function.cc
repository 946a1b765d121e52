#include <deal.II/base/function_parser.h>

#include <sarcomere/utilities/input.h>
#include <sarcomere/utilities/space_time_function.h>

#include <utility>

namespace sarcomere
{
  SpaceTimeFunction::SpaceTimeFunction(const std::string &expression,
                                       const unsigned int n_components,
                                       const std::string &entry)
    : expression(expression)
    , n(n_components)
    , entry(entry)
  {
    // A syntax error shows here, naming the entry.
    parsers.get() = make_function_parser<3>(expression, n, "x,y,z,t", entry);
  }

  SpaceTimeFunction::SpaceTimeFunction(
    std::shared_ptr<const TimeFunction> function)
    : n(1)
    , time_function(std::move(function))
  {}

  SpaceTimeFunction::~SpaceTimeFunction() = default;

  double
  SpaceTimeFunction::value(const Point<3>    &x,
                           const double       t,
                           const unsigned int component) const
  {
    if (time_function)
      return time_function->value(t);
    std::shared_ptr<FunctionParser<3>> &parser = parsers.get();
    if (!parser)
      parser = make_function_parser<3>(expression, n, "x,y,z,t", entry);
    parser->set_time(t);
    return parser->value(x, component);
  }

  unsigned int
  SpaceTimeFunction::n_components() const
  {
    return n;
  }

  SpaceTimeFunction::AtTime::AtTime(const SpaceTimeFunction &function,
                                    const double             t)
    : Function<3>(function.n_components(), t)
    , function(function)
    , t(t)
  {}

  double
  SpaceTimeFunction::AtTime::value(const Point<3>    &x,
                                   const unsigned int component) const
  {
    return function.value(x, t, component);
  }
} // namespace sarcomere
