// Time-step control: steps of Time/Time step that never cross a point of
// the nominal grid k * Time step, halved when Newton fails and doubled back
// after each success. A step is never smaller than Time step /
// 2^(Maximum step cuts), and a run stops after Maximum failed steps failures
// in all: a load that fails from some time on ends the run with a message
// instead of shrinking the step without end.
#ifndef sarcomere_solver_step_control_h
#define sarcomere_solver_step_control_h

#include <sarcomere/base/state.h>
#include <sarcomere/solver/solver_parameters.h>

#include <string>

namespace sarcomere
{
  class StepControl
  {
  public:
    explicit StepControl(const TimeParameters &parameters);

    // Whether t has reached the end time.
    bool
    finished(const double t) const;

    // The end of the next step from the accepted time t.
    double
    next_time(const double t) const;

    // The step to t_new converged: grow the step back towards its nominal
    // size.
    void
    accept();

    // The step to t_new failed: halve the step, or throw with `reason` if
    // the step is already the smallest or the budget of failures is spent.
    void
    reject(const double t_new, const std::string &reason);

    double
    step_size() const
    {
      return dt;
    }

    // Everything the control remembers, under the name "step control".
    void
    save(StateMap &state) const
    {
      state["step control"] = {dt, double(level), double(failures)};
    }
    void
    load(const StateMap &state)
    {
      const auto &s = state_entry(state, "step control", 3);
      dt            = s[0];
      level         = static_cast<unsigned int>(s[1]);
      failures      = static_cast<unsigned int>(s[2]);
    }

  private:
    const TimeParameters &parameters;
    double                dt;
    unsigned int          level    = 0; // dt = Time step / 2^level
    unsigned int          failures = 0; // in the whole run
  };
} // namespace sarcomere

#endif
