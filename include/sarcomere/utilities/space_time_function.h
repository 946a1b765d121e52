// An expression of (x, y, z, t), or a function of time only (a load's time
// course: a time series, a benchmark's pressure), evaluated at a point and a
// time given as arguments: const and thread-safe, with no time of its own,
// so that one parsed function serves every solver and thread (loads,
// prescribed tensions, Dirichlet values). Each thread evaluates its own copy
// of an expression's parser, whose time it sets before each evaluation.
#ifndef sarcomere_utilities_space_time_function_h
#define sarcomere_utilities_space_time_function_h

#include <deal.II/base/function.h>
#include <deal.II/base/point.h>
#include <deal.II/base/thread_local_storage.h>

#include <memory>
#include <string>

namespace dealii
{
  template <int dim>
  class FunctionParser;
}

namespace sarcomere
{
  using namespace dealii;

  // A scalar function of time; value() must be const and thread-safe.
  class TimeFunction
  {
  public:
    virtual ~TimeFunction() = default;

    virtual double
    value(const double t) const = 0;
  };

  class SpaceTimeFunction
  {
  public:
    // `n_components` ';'-separated expressions in x, y, z, t; a syntax
    // error names `entry`.
    SpaceTimeFunction(const std::string &expression,
                      const unsigned int n_components,
                      const std::string &entry);
    // One component, the same at every point: function(t).
    explicit SpaceTimeFunction(std::shared_ptr<const TimeFunction> function);
    ~SpaceTimeFunction();

    double
    value(const Point<3>    &x,
          const double       t,
          const unsigned int component = 0) const;

    unsigned int
    n_components() const;

    // The function of x at the fixed time t, for deal.II's VectorTools.
    class AtTime : public Function<3>
    {
    public:
      AtTime(const SpaceTimeFunction &function, const double t);
      double
      value(const Point<3> &x, const unsigned int component) const override;

    private:
      const SpaceTimeFunction &function;
      const double             t;
    };

  private:
    const std::string                         expression;
    const unsigned int                        n;
    const std::string                         entry;
    const std::shared_ptr<const TimeFunction> time_function;
    mutable Threads::ThreadLocalStorage<std::shared_ptr<FunctionParser<3>>>
      parsers;
  };
} // namespace sarcomere

#endif
