// The one recoverable failure of a time step: the step cannot be completed
// from this trial (an inverted element, a law's local solve that failed, a
// linear-solver breakdown, a non-finite residual) but may succeed with a
// smaller step. Every other exception is an error that stops the run,
// naming what failed.
#ifndef sarcomere_base_step_failure_h
#define sarcomere_base_step_failure_h

#include <stdexcept>
#include <string>

namespace sarcomere
{
  class StepFailure : public std::runtime_error
  {
  public:
    using std::runtime_error::runtime_error;
  };
} // namespace sarcomere

#endif
