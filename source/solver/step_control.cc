#include <deal.II/base/exceptions.h>

#include <sarcomere/solver/step_control.h>

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>

namespace sarcomere
{
  using namespace dealii;

  StepControl::StepControl(const TimeParameters &parameters)
    : parameters(parameters)
    , dt(parameters.time_step)
  {}

  bool
  StepControl::finished(const double t) const
  {
    return t >= parameters.end_time * (1 - 1e-12);
  }

  double
  StepControl::next_time(const double t) const
  {
    // Times on the nominal grid are exact multiples (no accumulated
    // round-off), so activation switches at grid times fall on step ends.
    const double nominal = parameters.time_step;
    const double next_k  = std::floor(t / nominal + 1e-9) + 1;
    double t_new = std::min({t + dt, next_k * nominal, parameters.end_time});
    if (std::abs(t_new - next_k * nominal) < 1e-9 * nominal)
      t_new = next_k * nominal;
    return t_new;
  }

  void
  StepControl::accept()
  {
    if (level > 0)
      --level;
    dt = std::ldexp(parameters.time_step, -int(level));
  }

  void
  StepControl::reject(const double t_new, const std::string &reason)
  {
    ++failures;
    std::ostringstream message;
    message << std::setprecision(10)
            << "Newton's method did not converge at t = " << t_new
            << " with the step " << dt << ", ";
    if (level >= parameters.max_step_cuts)
      message << "the smallest allowed (Time/Time step / 2^"
              << parameters.max_step_cuts << ", Time/Maximum step cuts); "
              << reason << ".";
    else
      message << "after " << failures << " failed steps in all (Time/Maximum "
              << "failed steps); " << reason << ".";
    AssertThrow(level < parameters.max_step_cuts &&
                  failures <= parameters.max_failed_steps,
                ExcMessage(message.str()));
    ++level;
    dt = std::ldexp(parameters.time_step, -int(level));
  }
} // namespace sarcomere
