// The one recoverable failure of a time step: the step cannot be completed
// from this trial (an inverted element, a law's local solve that failed, a
// linear-solver breakdown, a non-finite residual) but may succeed with a
// smaller step. Every other exception is an error that stops the run,
// naming what failed.
#ifndef sarcomere_base_step_failure_h
#define sarcomere_base_step_failure_h

#include <new>
#include <stdexcept>
#include <string>

namespace sarcomere
{
  class StepFailure : public std::runtime_error
  {
  public:
    using std::runtime_error::runtime_error;
  };

  // Runs a call of the linear solver, `f`: its failure (a singular matrix,
  // FGMRES that does not converge) becomes a StepFailure; running out of
  // memory stays what it is.
  template <typename Function>
  auto
  linear_solver_step(const Function &f)
  {
    try
      {
        return f();
      }
    catch (const StepFailure &)
      {
        throw;
      }
    catch (const std::bad_alloc &)
      {
        throw;
      }
    catch (const std::exception &exc)
      {
        throw StepFailure(std::string("linear solver: ") + exc.what());
      }
  }
} // namespace sarcomere

#endif
