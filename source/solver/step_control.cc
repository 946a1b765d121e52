#include <deal.II/base/exceptions.h>

#include <sarcomere/solver/step_control.h>

#include <algorithm>
#include <cmath>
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
    cuts = 0;
    dt   = std::min(2 * dt, parameters.time_step);
  }

  void
  StepControl::reject(const double t_new, const std::string &reason)
  {
    std::ostringstream message;
    message << "Newton's method did not converge at t = " << t_new << " after "
            << cuts << " step cuts (Time/Maximum step cuts); " << reason << ".";
    AssertThrow(cuts < parameters.max_step_cuts, ExcMessage(message.str()));
    ++cuts;
    dt *= 0.5;
  }
} // namespace sarcomere
